#pragma once

namespace dve {

/// Wall time spent in each part of a run [s], for the real-time factor breakdown. Kept apart
/// from LoopSummary because it differs between equal runs.
struct LoopTiming {
  double physics_s = 0.0;    ///< attitude loop, mixer and MuJoCo step (or kinematic placement)
  double render_s = 0.0;     ///< onboard RGB + depth render
  double sensors_s = 0.0;    ///< camera, depth and IMU models
  double front_end_s = 0.0;  ///< feature detection and description
  double filter_s = 0.0;     ///< EKF propagation and updates
  double control_s = 0.0;    ///< position controller
};

}  // namespace dve
