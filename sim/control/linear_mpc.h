#pragma once

#include <Eigen/Dense>
#include <vector>

#include "sim/control/box_qp.h"
#include "sim/scenario/control_config.h"

namespace dve {

inline constexpr int kMpcStates = 8;  ///< [p_W (3), v_W (3), roll_I, pitch_I]
inline constexpr int kMpcInputs = 3;  ///< [roll command, pitch command, thrust / mass - g]
using MpcState = Eigen::Matrix<double, kMpcStates, 1>;
using MpcInput = Eigen::Matrix<double, kMpcInputs, 1>;

/// The MPC's prediction model, continuous and discretised at the prediction step. Velocity is
/// in W; roll and pitch are Euler angles expressed in the yaw-aligned frame; the disturbance is
/// an acceleration in W [m/s^2] entering the velocity rows.
struct MpcModel {
  Eigen::Matrix<double, kMpcStates, kMpcStates> a_continuous;
  Eigen::Matrix<double, kMpcStates, kMpcInputs> b_continuous;
  Eigen::Matrix<double, kMpcStates, 3> bd_continuous;
  Eigen::Matrix<double, kMpcStates, kMpcStates> a;   ///< expm(A Ts)
  Eigen::Matrix<double, kMpcStates, kMpcInputs> b;   ///< int_0^Ts expm(A s) ds B, exact
  Eigen::Matrix<double, kMpcStates, 3> bd;           ///< the same for the disturbance
};

/// Builds the model of mav_linear_mpc: p' = v, v' = -D v + [g pitch, -g roll, T_dev] + d,
/// roll' = (K roll_cmd - roll) / tau (pitch alike). The input matrices are integrated exactly
/// (matrix exponential of the augmented system) where mav_linear_mpc uses a Riemann sum.
MpcModel BuildMpcModel(const MpcConfig& config);

/// Iterates the discrete Riccati equation P <- A'PA - A'PB (B'PB + R)^-1 B'PA + Q from P = Q.
Eigen::Matrix<double, kMpcStates, kMpcStates> SolveDiscreteRiccati(
    const MpcModel& model, const Eigen::Matrix<double, kMpcStates, kMpcStates>& q,
    const Eigen::Matrix<double, kMpcInputs, kMpcInputs>& r, int iterations);

/// One MPC problem: where the vehicle is, where the reference wants it over the horizon, and
/// the input that holds each reference point in steady state.
struct MpcProblem {
  MpcState x0 = MpcState::Zero();      ///< measured state
  std::vector<MpcState> x_ref;         ///< steady states at steps 1..N (N entries)
  std::vector<MpcInput> u_ref;         ///< steady inputs at steps 0..N-1 (N entries)
  MpcInput u_previous = MpcInput::Zero();  ///< input applied over the last control period
  Eigen::Vector3d disturbance = Eigen::Vector3d::Zero();  ///< d in W [m/s^2]
};

/// Result of one MPC solve.
struct MpcSolution {
  MpcInput u0 = MpcInput::Zero();  ///< first input of the plan, within the bounds
  Eigen::VectorXd plan;            ///< all N inputs, stacked
  bool used_fallback = false;      ///< the QP failed and the LQR law gave u0
  /// The closed-form minimiser satisfied every bound, so it is the QP's solution and ALGLIB
  /// was not called (MpcConfig::unconstrained_first).
  bool closed_form = false;
  int qp_termination_type = 0;     ///< ALGLIB's completion code
  int qp_iterations = 0;
};

/// Linear MPC of Kamel et al. (mav_control_rw): cost sum_{k=1}^{N-1} |x_k - x_ref,k|_Q^2 +
/// |x_N - x_ref,N|_P^2 + sum_{k=0}^{N-1} |u_k - u_ref,k|_R^2 + |u_k - u_{k-1}|_Rdelta^2, with
/// P from the discrete Riccati equation and box bounds on every u_k, condensed to a QP in the N
/// stacked inputs and solved by BoxQp (ALGLIB QuickQP). With unconstrained_first, the
/// closed-form minimiser -H^-1 g is tried first: when it satisfies every bound it is the QP's
/// unique solution (H > 0 and no constraint active), and ALGLIB is called only otherwise. When
/// the QP fails, the LQR law u0 = u_ref,0 + K (x_ref,1 - x0) (clamped) stands in, and the
/// solution says so.
class LinearMpc {
 public:
  explicit LinearMpc(const MpcConfig& config);

  /// Solves the problem; warm-starts from the previous plan shifted by one step.
  MpcSolution Solve(const MpcProblem& problem);

  /// The QP of a problem: Hessian H (constant) and gradient g of 0.5 U'HU + g'U.
  const Eigen::MatrixXd& hessian() const { return hessian_; }
  Eigen::VectorXd Gradient(const MpcProblem& problem) const;
  /// argmin of the QP without bounds, -H^-1 g (for tests and diagnostics).
  Eigen::VectorXd SolveUnconstrained(const MpcProblem& problem) const;

  const MpcModel& model() const { return model_; }
  const Eigen::Matrix<double, kMpcInputs, kMpcStates>& lqr_gain() const { return lqr_gain_; }
  const MpcInput& u_min() const { return u_min_; }
  const MpcInput& u_max() const { return u_max_; }
  int horizon() const { return horizon_; }

 private:
  int horizon_;
  MpcModel model_;
  MpcInput u_min_, u_max_;
  Eigen::Matrix<double, kMpcInputs, kMpcStates> lqr_gain_;
  bool unconstrained_first_;
  // The gradient is linear in the problem data: g = gx0 x0 + gd d + gxref X_ref + guref U_ref
  // + guprev u_prev, from the prediction X = phi x0 + gamma U + lambda d (X = [x_1; ...; x_N]).
  Eigen::MatrixXd gradient_x0_, gradient_d_, gradient_x_ref_, gradient_u_ref_, gradient_u_prev_;
  Eigen::MatrixXd hessian_;
  Eigen::LLT<Eigen::MatrixXd> hessian_llt_;
  BoxQp qp_;
  Eigen::VectorXd last_plan_;
};

}  // namespace dve
