// `dve bench filter` runs end to end. Its speed targets are the benchmark's business (it exits 1
// when a median misses one); a loaded CI machine may miss them, so only "it ran and measured"
// is checked here: exit 0 or 1, never 2, and every line of the result.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/test_utilities/run_dve.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

TEST(BenchFilterCommandTest, MeasuresPropagationAndUpdate) {
  const testing::DveResult r = testing::RunDve("bench filter --propagation-runs 20 --update-runs 3");
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("propagation step   median"));
  EXPECT_THAT(r.output, HasSubstr("baseline dense Phi P Phi^T median"));
  EXPECT_THAT(r.output, HasSubstr("update, 25 used"));  // every tracked feature was used
}

TEST(BenchFilterCommandTest, RejectsABadRunCount) {
  const testing::DveResult r = testing::RunDve("bench filter --update-runs 0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--update-runs"));
}

}  // namespace
}  // namespace dve
