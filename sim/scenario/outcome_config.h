#pragma once

#include "estimator/core/config.h"

namespace dve {

/// When a run stops before its duration, and so which outcome it ends in (sim/run/run_outcome.h).
/// After a divergence, a loss or a crash the run stops and is scored up to that moment: a
/// vehicle that flies on, on a diverged estimate, only adds metres of error that say nothing.
struct OutcomeConfig {
  /// Estimator runs end as `lost` when the estimate's position is further than this from the
  /// truth, |p_WB_estimate - p_WB_true| [m]; 0 never. The estimator starts at the truth, so both
  /// share W. 1 m is ten times the paper flight's ATE criterion: a filter this far off is not
  /// coming back, whether or not it noticed.
  double lost_error_m = 1.0;
  /// Flights end as `crashed` when a geom of the vehicle touches a geom of the world after it
  /// has been clear of them (a vehicle that starts on the floor may rest there until take-off).
  bool detect_crashes = true;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("lost_error_m", lost_error_m);
    a.Field("detect_crashes", detect_crashes);
  }
  void Validate() const { RequireAtLeast("lost_error_m", lost_error_m, 0.0); }
};

}  // namespace dve
