#pragma once

#include "estimator/core/config.h"

namespace dve {

/// What a run must achieve for `dve run` to exit 0. A bound of 0 is not checked.
struct PassCriteriaConfig {
  double tracking_rms_max_m = 0.0;    ///< RMS of |p_WB - p_ref| over the run [m]
  double tracking_error_max_m = 0.0;  ///< largest |p_WB - p_ref| [m]
  /// True roll and pitch never exceed control.mpc.roll_max_deg / pitch_max_deg.
  bool tilt_within_limits = false;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("tracking_rms_max_m", tracking_rms_max_m);
    a.Field("tracking_error_max_m", tracking_error_max_m);
    a.Field("tilt_within_limits", tilt_within_limits);
  }
  void Validate() const {
    RequireAtLeast("tracking_rms_max_m", tracking_rms_max_m, 0.0);
    RequireAtLeast("tracking_error_max_m", tracking_error_max_m, 0.0);
  }
};

}  // namespace dve
