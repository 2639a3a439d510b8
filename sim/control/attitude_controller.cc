#include "sim/control/attitude_controller.h"

#include <cmath>

#include "estimator/core/so3.h"

namespace dve {

AttitudeController::AttitudeController(const AttitudeControlConfig& config,
                                       const MultirotorGeometry& geometry)
    : config_(config), inertia_B_(geometry.inertia_B), mixer_(geometry) {}

MixerResult AttitudeController::Update(const AttitudeCommand& command,
                                       const Eigen::Quaterniond& q_WB,
                                       const Eigen::Vector3d& w_WB_B, double dt_s) {
  const Eigen::Vector3d rpy = so3::ToRollPitchYaw(q_WB);
  const double roll = rpy.x(), pitch = rpy.y();
  const double roll_rate = config_.angle_gain * (command.roll - roll);
  const double pitch_rate = config_.angle_gain * (command.pitch - pitch);
  // Z-Y-X Euler rates to body rates.
  const double sr = std::sin(roll), cr = std::cos(roll);
  const double sp = std::sin(pitch), cp = std::cos(pitch);
  const Eigen::Vector3d w_demand(roll_rate - sp * command.yaw_rate,
                                 cr * pitch_rate + sr * cp * command.yaw_rate,
                                 -sr * pitch_rate + cr * cp * command.yaw_rate);

  const Eigen::Vector3d rate_error = w_demand - w_WB_B;
  const double limit = config_.rate_integral_limit;
  rate_error_integral_ =
      (rate_error_integral_ + rate_error * dt_s).cwiseMax(-limit).cwiseMin(limit);
  const Eigen::Vector3d alpha =
      config_.rate_gain * rate_error + config_.rate_integral_gain * rate_error_integral_;
  const Eigen::Vector3d torque = inertia_B_ * alpha + w_WB_B.cross(inertia_B_ * w_WB_B);

  MixerResult mixed = mixer_.Mix(command.thrust_N, torque);
  if (mixed.yaw_reduced || mixed.tilt_reduced || mixed.clamped) ++saturated_ticks_;
  return mixed;
}

}  // namespace dve
