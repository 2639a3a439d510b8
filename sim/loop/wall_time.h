#pragma once

#include <chrono>

/// Wall time of the loop's parts (render, sensor models, front end, filter, control, physics),
/// as `dve run` reports it. Never part of the simulation: simulated time is TimeNs.
namespace dve {

using WallClock = std::chrono::steady_clock;

/// Wall time since `start` [s].
inline double SecondsSince(WallClock::time_point start) {
  return std::chrono::duration<double>(WallClock::now() - start).count();
}

}  // namespace dve
