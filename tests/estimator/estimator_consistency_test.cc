// Consistency of the estimator over 50 seeds of the loop scenario (tests/estimator/
// loop_scenario.h): about 13 s of CPU, labelled slow.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/estimator/loop_scenario.h"

namespace dve {
namespace {

using namespace loop_scenario;

TEST(EstimatorConsistencyTest, AverageNeesOver50SeedsIsInThe95PercentBand) {
  // Average NEES over N = 50 runs at the end of a 20 s run; for 3 DoF its 95 % band is
  // [chi2_150(0.025), chi2_150(0.975)] / 50 = [2.36, 3.72] (research notes, section 3.2).
  constexpr int kRuns = 50;
  double sum_p = 0.0, sum_r = 0.0;
  for (int seed = 1; seed <= kRuns; ++seed) {
    const RunLog log = RunSeed(1000 + seed, 20.0);
    const auto& last = log.frames.back();
    ASSERT_EQ(last.estimate.status, EstimatorStatus::kTracking) << "seed " << seed;
    const auto e = testing::ComputePoseError(last.estimate, last.truth.p_WI, last.truth.R_WI);
    sum_p += e.nees_position;
    sum_r += e.nees_orientation;
  }
  const double nees_p = sum_p / kRuns, nees_r = sum_r / kRuns;
  std::printf("average NEES over %d runs: position %.3f, orientation %.3f\n", kRuns, nees_p,
              nees_r);
  EXPECT_GE(nees_p, 2.36);
  EXPECT_LE(nees_p, 3.72);
  EXPECT_GE(nees_r, 2.36);
  EXPECT_LE(nees_r, 3.72);
}

}  // namespace
}  // namespace dve
