#include "sim/control/position_controller.h"

#include <algorithm>
#include <cmath>

#include "estimator/core/so3.h"

namespace dve {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

PositionController::PositionController(const MpcConfig& config, double control_period_s)
    : config_(config),
      dt_s_(control_period_s),
      mpc_(config),
      observer_(config.observer, control_period_s) {
  u_previous_.setZero();
}

void PositionController::SteadyState(const FlightReferencePoint& r, const Eigen::Vector3d& d,
                                     MpcState& x_ss, MpcInput& u_ss) const {
  // Invert v' = -D v + [g pitch, -g roll, T_dev] + d at the reference velocity and acceleration.
  const Eigen::Vector3d& drag = config_.drag_coefficients;
  const Eigen::Vector3d need = r.a_W + drag.cwiseProduct(r.v_W) - d;
  u_ss << -need.y() / kGravity / config_.roll_gain, need.x() / kGravity / config_.pitch_gain,
      need.z();
  u_ss = u_ss.cwiseMax(mpc_.u_min()).cwiseMin(mpc_.u_max());
  x_ss << r.p_W, r.v_W, config_.roll_gain * u_ss[0], config_.pitch_gain * u_ss[1];
}

AttitudeCommand PositionController::Update(double t_s, const StateEstimate& x,
                                           const FlightReference& reference) {
  ++report_.updates;
  const Eigen::Vector3d rpy = so3::ToRollPitchYaw(x.q_WB);
  const double roll = rpy.x(), pitch = rpy.y(), yaw = rpy.z();
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  // Roll and pitch in the yaw-aligned frame (mav_linear_mpc's state).
  const double roll_i = cy * roll - sy * pitch;
  const double pitch_i = sy * roll + cy * pitch;

  observer_.Update(a_model_W_, x.v_WB_W);

  const FlightReferencePoint now = reference.At(t_s);
  const Eigen::Vector3d error = now.p_W - x.p_WB;
  if (!config_.enable_integrator || error.norm() > config_.antiwindup_ball_m) {
    error_integral_.setZero();
  } else {
    const double limit = config_.integrator_limit_m_s;
    error_integral_ = (error_integral_ + error * dt_s_).cwiseMax(-limit).cwiseMin(limit);
  }
  Eigen::Vector3d d = config_.enable_offset_free ? observer_.disturbance()
                                                 : Eigen::Vector3d::Zero();
  const Eigen::Vector3d ki(config_.integrator_gain_xy, config_.integrator_gain_xy,
                           config_.integrator_gain_z);
  d -= ki.cwiseProduct(error_integral_);

  MpcProblem problem;
  problem.x0 << x.p_WB, x.v_WB_W, roll_i, pitch_i;
  problem.u_previous = u_previous_;
  problem.disturbance = d;
  const int n = mpc_.horizon();
  problem.x_ref.resize(n);
  problem.u_ref.resize(n);
  // Steady states along the reference at the prediction steps 0..N: inputs for steps 0..N-1,
  // states for steps 1..N.
  MpcState x_ss;
  SteadyState(now, d, x_ss, problem.u_ref[0]);
  for (int k = 1; k <= n; ++k) {
    MpcInput u_ss;
    SteadyState(reference.At(t_s + k * config_.prediction_step_s), d, problem.x_ref[k - 1], u_ss);
    if (k < n) problem.u_ref[k] = u_ss;
  }

  const MpcSolution solution = mpc_.Solve(problem);
  if (solution.used_fallback) {
    ++report_.lqr_fallbacks;
  } else if (solution.closed_form) {
    ++report_.closed_form_solves;
  } else {
    ++report_.qp_solves;
  }
  report_.max_qp_iterations = std::max(report_.max_qp_iterations, solution.qp_iterations);
  const int nu = kMpcInputs;
  bool on_bound = false;
  for (int k = 0; k < n && !on_bound; ++k) {
    const MpcInput u = solution.plan.segment<kMpcInputs>(nu * k);
    on_bound = ((u - mpc_.u_min()).array() < 1e-9).any() ||
               ((mpc_.u_max() - u).array() < 1e-9).any();
  }
  if (on_bound) ++report_.bound_active_updates;

  const MpcInput& u = solution.u0;
  u_previous_ = u;
  a_model_W_ = Eigen::Vector3d(-config_.drag_coefficients.x() * x.v_WB_W.x() + kGravity * pitch_i,
                               -config_.drag_coefficients.y() * x.v_WB_W.y() - kGravity * roll_i,
                               -config_.drag_coefficients.z() * x.v_WB_W.z() + u[2]);
  trace_.u = u;
  trace_.disturbance_W = d;
  trace_.position_error_integral = error_integral_;

  // mav_linear_mpc's output mapping: collective from the tilt, tilt commands scaled by g / T so
  // that the horizontal acceleration is the model's g * angle, rotated back into the body yaw.
  const double thrust = (u[2] + kGravity) / (std::cos(roll) * std::cos(pitch));  // [m/s^2]
  const double ux = u[1] * kGravity / thrust;
  const double uy = u[0] * kGravity / thrust;
  AttitudeCommand command;
  const double roll_max = config_.roll_max_deg * kDegToRad;
  const double pitch_max = config_.pitch_max_deg * kDegToRad;
  command.roll = std::clamp(ux * sy + uy * cy, -roll_max, roll_max);
  command.pitch = std::clamp(ux * cy - uy * sy, -pitch_max, pitch_max);
  command.thrust_N = thrust * config_.mass_kg;
  const double yaw_rate_max = config_.yaw_rate_max_deg_s * kDegToRad;
  command.yaw_rate = std::clamp(config_.yaw_gain * WrapAngle(now.yaw - yaw) + now.yaw_rate,
                                -yaw_rate_max, yaw_rate_max);
  return command;
}

}  // namespace dve
