#include "sim/loop/clock.h"

#include "estimator/core/assert.h"

namespace dve {

Schedule::Schedule(std::string name, TimeNs period_ns, TimeNs offset_ns)
    : name_(std::move(name)), period_ns_(period_ns), offset_ns_(offset_ns) {
  DVE_DEMAND(period_ns > 0 && offset_ns >= 0);
}

std::int64_t Schedule::FiringsUpTo(TimeNs t) const {
  return t < offset_ns_ ? 0 : (t - offset_ns_) / period_ns_ + 1;
}

TickClock::TickClock(TimeNs physics_period_ns) : period_ns_(physics_period_ns) {
  DVE_DEMAND(physics_period_ns > 0);
}

}  // namespace dve
