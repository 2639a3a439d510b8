#include "sim/study/study_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dve {
namespace {

// Reference values of Wilson's 95 % interval (z = 1.96), e.g. Newcombe (1998), table I:
// 81/263 -> [0.2553, 0.3662]; the others from the closed form, to 4 decimals.
TEST(StudyStatisticsTest, WilsonIntervalMatchesPublishedValues) {
  const WilsonInterval a = Wilson95(81, 263);
  EXPECT_NEAR(a.low, 0.2553, 1e-4);
  EXPECT_NEAR(a.high, 0.3662, 1e-4);
  const WilsonInterval all = Wilson95(20, 20);  // never [1, 1]: 20 passes do not prove 100 %
  EXPECT_NEAR(all.low, 0.8389, 1e-4);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  const WilsonInterval none = Wilson95(0, 10);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.2775, 1e-4);
  const WilsonInterval empty = Wilson95(0, 0);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
}

TEST(StudyStatisticsTest, SummariseInterpolatesAsNumpy) {
  // numpy: median([4, 1, 3, 2]) = 2.5, percentile(..., 90) = 3.7, mean 2.5.
  const SampleSummary s = Summarise({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_NEAR(s.p90, 3.7, 1e-12);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_EQ(s.n, 4);
  EXPECT_TRUE(std::isnan(Summarise({}).median));
}

}  // namespace
}  // namespace dve
