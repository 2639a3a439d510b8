#include "sim/sensors/ziggurat_normal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dve {
namespace {

TEST(ZigguratNormalTest, SolvedTailStartMatchesMarsagliaAndTsang) {
  // Their published r for 256 layers; the bisection converges to double precision, and 1e-9
  // leaves room for the last digits of erfc.
  EXPECT_NEAR(ZigguratTailStart(), 3.6541528853610088, 1e-9);
}

void CheckMomentsAndTails(const std::vector<double>& draws) {
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond_1 = 0, beyond_3 = 0, beyond_tail = 0;
  for (const double x : draws) {
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    beyond_1 += std::fabs(x) > 1.0;
    beyond_3 += std::fabs(x) > 3.0;
    beyond_tail += std::fabs(x) > 3.6541528853610088;
  }
  const double n = static_cast<double>(draws.size());
  const double mean = sum / n;
  // Bounds are 5 standard errors of each estimate under N(0, 1): sd(mean) = 1/sqrt(n),
  // sd(m2) = sqrt(2/n), sd(m4) = sqrt(96/n), sd(count fraction) = sqrt(p(1-p)/n).
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
  const auto expect_fraction = [n](int count, double p) {
    EXPECT_NEAR(count / n, p, 5.0 * std::sqrt(p * (1 - p) / n)) << "p = " << p;
  };
  expect_fraction(beyond_1, std::erfc(1.0 / std::sqrt(2.0)));
  expect_fraction(beyond_3, std::erfc(3.0 / std::sqrt(2.0)));
  expect_fraction(beyond_tail, std::erfc(3.6541528853610088 / std::sqrt(2.0)));
}

TEST(ZigguratNormalTest, MomentsAndTailsMatchTheStandardNormal) {
  RandomStream stream(7, "ziggurat_test");
  std::vector<double> draws(4'000'000);
  for (double& x : draws) x = ZigguratNormal(stream);
  CheckMomentsAndTails(draws);
}

TEST(ZigguratNormalTest, FloatFillMatchesTheStandardNormal) {
  RandomStream stream(8, "ziggurat_test");
  std::vector<float> floats(4'000'001);  // odd, so the last single draw is used too
  FillZigguratNormals(floats.data(), floats.size(), stream);
  CheckMomentsAndTails(std::vector<double>(floats.begin(), floats.end()));
}

TEST(ZigguratNormalTest, SameStreamGivesSameDraws) {
  RandomStream a(3, "z"), b(3, "z"), c(3, "other");
  std::vector<double> xa, xb, xc;
  for (int i = 0; i < 1000; ++i) {
    xa.push_back(ZigguratNormal(a));
    xb.push_back(ZigguratNormal(b));
    xc.push_back(ZigguratNormal(c));
  }
  EXPECT_EQ(xa, xb);
  EXPECT_NE(xa, xc);
}

}  // namespace
}  // namespace dve
