#pragma once

#include <cstdint>
#include <string>

#include "estimator/core/time.h"

namespace dve {

/// A periodic stage of the loop: fires at offset + k * period for k = 0, 1, ..., computed on
/// integers, so firing times never drift however long the run.
class Schedule {
 public:
  Schedule(std::string name, TimeNs period_ns, TimeNs offset_ns = 0);

  bool FiresAt(TimeNs t) const { return t >= offset_ns_ && (t - offset_ns_) % period_ns_ == 0; }
  /// Time of firing number k [ns].
  TimeNs FiringTime(std::int64_t k) const { return offset_ns_ + k * period_ns_; }
  /// How many times it has fired in [0, t].
  std::int64_t FiringsUpTo(TimeNs t) const;

  const std::string& name() const { return name_; }
  TimeNs period_ns() const { return period_ns_; }
  TimeNs offset_ns() const { return offset_ns_; }
  double rate_hz() const { return 1e9 / static_cast<double>(period_ns_); }

 private:
  std::string name_;
  TimeNs period_ns_;
  TimeNs offset_ns_;
};

/// The loop's clock: counts physics ticks; now = tick * period, never a sum of floats.
class TickClock {
 public:
  explicit TickClock(TimeNs physics_period_ns);
  void Advance() { ++tick_; }
  std::int64_t tick() const { return tick_; }
  TimeNs now_ns() const { return tick_ * period_ns_; }
  TimeNs period_ns() const { return period_ns_; }

 private:
  TimeNs period_ns_;
  std::int64_t tick_ = 0;
};

}  // namespace dve
