#pragma once

#include <Eigen/Core>

#include "estimator/core/estimate.h"
#include "sim/control/attitude_controller.h"
#include "sim/control/disturbance_observer.h"
#include "sim/control/flight_reference.h"
#include "sim/control/linear_mpc.h"
#include "sim/scenario/control_config.h"

namespace dve {

/// Counts over a run, for the report.
struct PositionControllerReport {
  long updates = 0;              ///< controller ticks
  long closed_form_solves = 0;   ///< ticks whose unconstrained minimiser met every bound
  long qp_solves = 0;            ///< ALGLIB QP solves that succeeded
  long lqr_fallbacks = 0;        ///< ticks on which the QP failed and the LQR law was used
  long bound_active_updates = 0; ///< ticks whose plan touched an input bound
  int max_qp_iterations = 0;     ///< most inner iterations of one QP solve
};

/// What the controller used on its last tick, for the recorder.
struct PositionControllerTrace {
  MpcInput u = MpcInput::Zero();                      ///< MPC input (yaw-aligned frame)
  Eigen::Vector3d disturbance_W = Eigen::Vector3d::Zero();  ///< d fed to the MPC [m/s^2]
  Eigen::Vector3d position_error_integral = Eigen::Vector3d::Zero();  ///< [m s]
};

/// Position controller: linear MPC on the state it is fed (an estimate, or the truth in
/// controller tests), with a disturbance observer and integral action for offset-free
/// tracking, mav_linear_mpc's mapping to roll, pitch and thrust, and yaw by yaw rate
/// (yaw_gain * heading error + reference yaw rate, saturated).
class PositionController {
 public:
  /// `control_period_s` is the time between Update calls.
  PositionController(const MpcConfig& config, double control_period_s);

  /// One control tick at time t_s [s] on the state `x` (p_WB, q_WB, v_WB_W are read).
  AttitudeCommand Update(double t_s, const StateEstimate& x, const FlightReference& reference);

  const PositionControllerReport& report() const { return report_; }
  const PositionControllerTrace& trace() const { return trace_; }
  const LinearMpc& mpc() const { return mpc_; }

  /// The steady state and input that hold reference point `r` against disturbance d (W,
  /// m/s^2) in the MPC's continuous model, within the input bounds.
  void SteadyState(const FlightReferencePoint& r, const Eigen::Vector3d& d, MpcState& x_ss,
                   MpcInput& u_ss) const;

 private:
  MpcConfig config_;
  double dt_s_;
  LinearMpc mpc_;
  DisturbanceObserver observer_;
  Eigen::Vector3d a_model_W_ = Eigen::Vector3d::Zero();  // MPC model accel since last tick
  MpcInput u_previous_ = MpcInput::Zero();
  Eigen::Vector3d error_integral_ = Eigen::Vector3d::Zero();
  PositionControllerReport report_;
  PositionControllerTrace trace_;
};

}  // namespace dve
