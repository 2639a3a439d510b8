#include "estimator/core/time.h"

#include <gtest/gtest.h>

namespace dve {
namespace {

TEST(TimeTest, SecondsConvertToWholeNanosecondsAndBack) {
  EXPECT_EQ(SecondsToNs(1.5), 1'500'000'000);
  EXPECT_EQ(SecondsToNs(-0.25), -250'000'000);
  EXPECT_DOUBLE_EQ(ToSeconds(2'500'000'000), 2.5);
}

TEST(TimeTest, PeriodsOfTheLoopRatesAreExact) {
  EXPECT_EQ(PeriodNs(1000.0), 1'000'000);
  EXPECT_EQ(PeriodNs(200.0), 5'000'000);
  EXPECT_EQ(PeriodNs(10.0), 100'000'000);
  EXPECT_EQ(PeriodNs(3.0), 333'333'333);  // rounded to the nearest nanosecond
}

}  // namespace
}  // namespace dve
