#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/control/mixer.h"
#include "sim/scenario/control_config.h"

namespace dve {

/// What the position controller asks of the attitude loop (the Pixhawk's interface).
struct AttitudeCommand {
  double roll = 0.0;      ///< Z-Y-X Euler roll of R_WB [rad]
  double pitch = 0.0;     ///< Z-Y-X Euler pitch of R_WB [rad]
  double yaw_rate = 0.0;  ///< heading rate d(yaw)/dt [rad/s]
  double thrust_N = 0.0;  ///< collective thrust along z_B [N]
};

/// Attitude loop and mixer at the physics rate, standing in for the Pixhawk autopilot. It reads
/// the TRUE attitude and body rates of the plant (a real autopilot has its own attitude filter;
/// its errors are not modelled here). Roll and pitch angle errors set Euler-angle rates
/// (angle_gain), the yaw rate is taken as commanded; the resulting body-rate demand is tracked
/// by a rate loop with integral action that computes torque = J alpha + w x J w; the Mixer turns
/// thrust and torque into rotor thrusts within their limits.
class AttitudeController {
 public:
  AttitudeController(const AttitudeControlConfig& config, const MultirotorGeometry& geometry);

  /// One physics tick: rotor thrusts [N] for `command`, given the attitude q_WB and body rates
  /// w_WB_B [rad/s]; `dt_s` is the tick length (for the integral).
  MixerResult Update(const AttitudeCommand& command, const Eigen::Quaterniond& q_WB,
                     const Eigen::Vector3d& w_WB_B, double dt_s);

  /// Ticks on which the mixer had to give something up, since construction.
  long saturated_ticks() const { return saturated_ticks_; }

 private:
  AttitudeControlConfig config_;
  Eigen::Matrix3d inertia_B_;
  Mixer mixer_;
  Eigen::Vector3d rate_error_integral_ = Eigen::Vector3d::Zero();
  long saturated_ticks_ = 0;
};

}  // namespace dve
