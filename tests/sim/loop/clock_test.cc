#include "sim/loop/clock.h"

#include <gtest/gtest.h>

#include <vector>

namespace dve {
namespace {

TEST(ClockTest, FiringTimesAreExactMultiplesAfterAMillionTicks) {
  TickClock clock(PeriodNs(1000.0));  // 1 kHz physics
  // IMU 200 Hz, camera 10 Hz, control 100 Hz, and one with an offset of 3 ticks.
  std::vector<Schedule> schedules = {Schedule("imu", PeriodNs(200.0)),
                                     Schedule("camera", PeriodNs(10.0)),
                                     Schedule("control", PeriodNs(100.0)),
                                     Schedule("offset", PeriodNs(200.0), 3 * PeriodNs(1000.0))};
  std::vector<std::int64_t> firings(schedules.size(), 0);
  constexpr std::int64_t kTicks = 1'000'000;
  for (std::int64_t tick = 0; tick <= kTicks; ++tick) {
    const TimeNs t = clock.now_ns();
    ASSERT_EQ(t, tick * 1'000'000);
    for (std::size_t i = 0; i < schedules.size(); ++i) {
      if (schedules[i].FiresAt(t)) {
        // Each firing is exactly the next offset + k * period.
        ASSERT_EQ(t, schedules[i].FiringTime(firings[i])) << schedules[i].name();
        ++firings[i];
      }
    }
    if (tick < kTicks) clock.Advance();
  }
  EXPECT_EQ(clock.now_ns(), 1'000 * kNsPerSecond);  // 10^6 ticks of 1 ms: 1000 s exactly
  EXPECT_EQ(firings[0], 200'001);
  EXPECT_EQ(firings[1], 10'001);
  EXPECT_EQ(firings[2], 100'001);
  EXPECT_EQ(firings[3], 200'000);  // the offset schedule misses t = 0 and fires up to 999.998 s
  for (std::size_t i = 0; i < schedules.size(); ++i) {
    EXPECT_EQ(schedules[i].FiringsUpTo(clock.now_ns()), firings[i]) << schedules[i].name();
  }
}

TEST(ClockTest, ScheduleReportsItsRate) {
  EXPECT_DOUBLE_EQ(Schedule("imu", PeriodNs(200.0)).rate_hz(), 200.0);
}

}  // namespace
}  // namespace dve
