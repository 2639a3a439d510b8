#include "sim/sensors/allan_deviation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dve {
namespace {

TEST(AllanDeviationTest, AlternatingSignalHasTheClosedFormDeviation) {
  // y = +1, -1, +1, ...: clusters of one sample differ by 2, so AVAR(1 sample) = 4 / 2 = 2.
  std::vector<double> y(1000);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = i % 2 == 0 ? 1.0 : -1.0;
  EXPECT_NEAR(OverlappingAllanDeviation(y, 1.0, 1), std::sqrt(2.0), 1e-12);
  // Clusters of two samples average to 0 exactly.
  EXPECT_NEAR(OverlappingAllanDeviation(y, 1.0, 2), 0.0, 1e-12);
}

TEST(AllanDeviationTest, LinesThroughExactPowerLawsAreRecovered) {
  // An ideal white-noise curve N / sqrt(tau) and a rate random walk K sqrt(tau / 3).
  std::vector<AllanPoint> white, walk;
  for (double tau = 0.1; tau < 1000.0; tau *= 1.5) {
    white.push_back({tau, 2e-3 / std::sqrt(tau)});
    walk.push_back({tau, 5e-5 * std::sqrt(tau / 3.0)});
  }
  EXPECT_NEAR(FitAllanSlope(white, 0.1, 10.0), -0.5, 1e-12);
  EXPECT_NEAR(ReadAllanLine(white, 0.1, 10.0, -0.5, 1.0), 2e-3, 1e-15);
  EXPECT_NEAR(FitAllanSlope(walk, 10.0, 1000.0), 0.5, 1e-12);
  EXPECT_NEAR(ReadAllanLine(walk, 10.0, 1000.0, 0.5, 3.0), 5e-5, 1e-17);
}

TEST(AllanDeviationTest, CurveSpansOneSampleToANinthOfTheLog) {
  std::vector<double> y(900, 0.0);
  const std::vector<AllanPoint> curve = AllanDeviationCurve(y, 0.01, 10);
  ASSERT_FALSE(curve.empty());
  EXPECT_DOUBLE_EQ(curve.front().tau_s, 0.01);
  EXPECT_LE(curve.back().tau_s, 1.0);
  EXPECT_GT(curve.back().tau_s, 0.75);
}

}  // namespace
}  // namespace dve
