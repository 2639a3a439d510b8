#pragma once

#include <cmath>
#include <cstdint>

namespace dve {

/// Time on the harness clock [ns]. Every timestamp in the project is one of these; seconds as
/// `double` appear only at the maths boundary (`ToSeconds(t1 - t0)`).
using TimeNs = std::int64_t;

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;

/// Seconds [s] to nanoseconds, rounded to the nearest nanosecond.
inline TimeNs SecondsToNs(double seconds) {
  return static_cast<TimeNs>(std::llround(seconds * static_cast<double>(kNsPerSecond)));
}

/// Nanoseconds to seconds [s].
inline constexpr double ToSeconds(TimeNs t) {
  return static_cast<double>(t) / static_cast<double>(kNsPerSecond);
}

/// The period [ns] of a rate [Hz], rounded to the nearest nanosecond.
inline TimeNs PeriodNs(double rate_hz) { return SecondsToNs(1.0 / rate_hz); }

}  // namespace dve
