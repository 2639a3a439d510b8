#include "sim/control/disturbance_observer.h"

#include <Eigen/Dense>
#include <algorithm>

namespace dve {

DisturbanceObserver::DisturbanceObserver(const DisturbanceObserverConfig& config, double dt_s)
    : config_(config), dt_s_(dt_s) {}

void DisturbanceObserver::Update(const Eigen::Vector3d& a_model_W, const Eigen::Vector3d& v_W) {
  const double r = config_.velocity_measurement_sigma * config_.velocity_measurement_sigma;
  if (!initialised_) {
    v_ = v_W;
    d_.setZero();
    for (auto& p : covariance_) {
      // Prior: velocity as measured; disturbance within about 1 m/s^2.
      p << r, 0.0, 0.0, 1.0;
    }
    initialised_ = true;
    return;
  }
  Eigen::Matrix2d f;
  f << 1.0, dt_s_, 0.0, 1.0;
  const Eigen::Matrix2d q = Eigen::Vector2d(
      config_.velocity_process_sigma * config_.velocity_process_sigma,
      config_.disturbance_process_sigma * config_.disturbance_process_sigma).asDiagonal();
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector2d s(v_[axis] + dt_s_ * (a_model_W[axis] + d_[axis]), d_[axis]);
    Eigen::Matrix2d& p = covariance_[axis];
    p = f * p * f.transpose() + q;
    const double innovation = v_W[axis] - s[0];
    const Eigen::Vector2d gain = p.col(0) / (p(0, 0) + r);
    s += gain * innovation;
    p -= gain * p.row(0);
    p = 0.5 * (p + p.transpose()).eval();
    v_[axis] = s[0];
    const double limit = config_.disturbance_limit[axis];
    d_[axis] = std::clamp(s[1], -limit, limit);
  }
}

}  // namespace dve
