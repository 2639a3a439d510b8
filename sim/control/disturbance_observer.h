#pragma once

#include <Eigen/Core>

#include "sim/scenario/control_config.h"

namespace dve {

/// Offset-free part of the MPC: per axis of W, a Kalman filter on [velocity, disturbance] with
/// v_{k+1} = v_k + dt (a_model,k + d_k) and d a random walk, measuring the fed-back velocity.
/// a_model is the MPC's own prediction (drag, tilt, thrust deviation), so d is what that model
/// misses: a wrong mass, wind, a tilted thrust axis.
class DisturbanceObserver {
 public:
  DisturbanceObserver(const DisturbanceObserverConfig& config, double dt_s);

  /// Prediction over one period with the model acceleration a_model_W [m/s^2] that applied
  /// during it, then the update with the measured velocity v_W [m/s]. The first call only
  /// initialises the velocity.
  void Update(const Eigen::Vector3d& a_model_W, const Eigen::Vector3d& v_W);

  /// Estimated disturbance acceleration in W [m/s^2], within the configured limits.
  Eigen::Vector3d disturbance() const { return d_; }

 private:
  DisturbanceObserverConfig config_;
  double dt_s_;
  bool initialised_ = false;
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d d_ = Eigen::Vector3d::Zero();
  Eigen::Matrix2d covariance_[3];
};

}  // namespace dve
