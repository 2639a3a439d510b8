#pragma once

#include <cstdint>
#include <string>

#include "sim/control/position_controller.h"

namespace dve {

/// What a run did, for its report and pass criteria. Sampled at the control rate.
struct LoopSummary {
  std::int64_t ticks = 0;          ///< physics ticks run
  double simulated_s = 0.0;        ///< simulated time [s]
  long samples = 0;                ///< control-rate samples taken
  double tracking_rms_m = 0.0;     ///< RMS of |p_WB - p_ref| (flights) [m]
  double tracking_max_m = 0.0;     ///< largest |p_WB - p_ref| (flights) [m]
  double max_abs_roll_rad = 0.0;   ///< largest |true roll| [rad]
  double max_abs_pitch_rad = 0.0;  ///< largest |true pitch| [rad]
  double path_length_m = 0.0;      ///< distance travelled by B [m]
  PositionControllerReport controller;  ///< MPC solves and LQR fallbacks (flights)
  long mixer_saturated_ticks = 0;  ///< physics ticks on which the mixer gave something up
  // Estimator-fed flights.
  long imu_samples = 0;            ///< IMU samples given to the estimator
  long camera_frames = 0;          ///< RGB-D frames given to the estimator
  bool diverged = false;           ///< the estimator declared divergence
  double divergence_t_s = 0.0;     ///< when [s]
  std::string divergence_reason;   ///< why (estimator/filter/frame_report.h Divergence)
};

}  // namespace dve
