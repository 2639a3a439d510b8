#pragma once

#include <cstdint>
#include <string>

#include "sim/control/position_controller.h"

namespace dve {

/// Why a run stopped before its duration (scenario key `outcome`).
enum class EarlyStop {
  kNone,      ///< ran to its duration
  kDiverged,  ///< the estimator declared divergence (its own report)
  kLost,      ///< the estimate's position error exceeded outcome.lost_error_m (the harness's test)
  kCrashed,   ///< a vehicle geom touched a world geom
};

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
  double max_position_error_m = 0.0;  ///< largest |p_WB estimate - p_WB true| [m]
  // Why the run stopped early, if it did.
  EarlyStop stop = EarlyStop::kNone;
  double stop_t_s = 0.0;           ///< when [s]
  std::string stop_reason;         ///< what happened, for people
};

}  // namespace dve
