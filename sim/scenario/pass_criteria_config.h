#pragma once

#include "estimator/core/config.h"

namespace dve {

/// What a run must achieve for `dve run` to exit 0. A bound of 0 is not checked.
struct PassCriteriaConfig {
  double tracking_rms_max_m = 0.0;    ///< RMS of |p_WB - p_ref| over the run [m]
  double tracking_error_max_m = 0.0;  ///< largest |p_WB - p_ref| [m]
  /// True roll and pitch never exceed control.mpc.roll_max_deg / pitch_max_deg.
  bool tilt_within_limits = false;
  /// Estimator-fed runs: ATE RMSE of the estimate after posyaw (4-DoF) alignment [m].
  double ate_rmse_max_m = 0.0;
  /// Estimator-fed runs: final position error (posyaw-aligned) in % of the distance travelled.
  double final_drift_max_percent = 0.0;
  /// Estimator-fed runs: the estimator never declared divergence.
  bool no_divergence = false;
  /// Estimator-fed runs with mapping: 90th percentile of the estimated map's accuracy, the
  /// distance from each of its voxels to the nearest voxel of the reference map [m].
  double map_accuracy_p90_max_m = 0.0;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("tracking_rms_max_m", tracking_rms_max_m);
    a.Field("tracking_error_max_m", tracking_error_max_m);
    a.Field("tilt_within_limits", tilt_within_limits);
    a.Field("ate_rmse_max_m", ate_rmse_max_m);
    a.Field("final_drift_max_percent", final_drift_max_percent);
    a.Field("no_divergence", no_divergence);
    a.Field("map_accuracy_p90_max_m", map_accuracy_p90_max_m);
  }
  void Validate() const {
    RequireAtLeast("tracking_rms_max_m", tracking_rms_max_m, 0.0);
    RequireAtLeast("tracking_error_max_m", tracking_error_max_m, 0.0);
    RequireAtLeast("ate_rmse_max_m", ate_rmse_max_m, 0.0);
    RequireAtLeast("final_drift_max_percent", final_drift_max_percent, 0.0);
    RequireAtLeast("map_accuracy_p90_max_m", map_accuracy_p90_max_m, 0.0);
  }
};

}  // namespace dve
