#include "sim/control/linear_mpc.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>

#include "estimator/core/assert.h"

namespace dve {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

}  // namespace

MpcModel BuildMpcModel(const MpcConfig& c) {
  MpcModel m;
  m.a_continuous.setZero();
  m.a_continuous(0, 3) = m.a_continuous(1, 4) = m.a_continuous(2, 5) = 1.0;
  m.a_continuous(3, 3) = -c.drag_coefficients.x();
  m.a_continuous(4, 4) = -c.drag_coefficients.y();
  m.a_continuous(5, 5) = -c.drag_coefficients.z();
  m.a_continuous(3, 7) = kGravity;   // pitch tilts thrust towards +x
  m.a_continuous(4, 6) = -kGravity;  // roll tilts thrust towards -y
  m.a_continuous(6, 6) = -1.0 / c.roll_time_constant_s;
  m.a_continuous(7, 7) = -1.0 / c.pitch_time_constant_s;
  m.b_continuous.setZero();
  m.b_continuous(5, 2) = 1.0;
  m.b_continuous(6, 0) = c.roll_gain / c.roll_time_constant_s;
  m.b_continuous(7, 1) = c.pitch_gain / c.pitch_time_constant_s;
  m.bd_continuous.setZero();
  m.bd_continuous.middleRows<3>(3).setIdentity();

  // expm of [[A, B, Bd], [0, 0, 0]] Ts holds expm(A Ts) and the exact zero-order-hold input
  // matrices int_0^Ts expm(A s) ds [B, Bd].
  constexpr int kAug = kMpcStates + kMpcInputs + 3;
  Eigen::Matrix<double, kAug, kAug> augmented = Eigen::Matrix<double, kAug, kAug>::Zero();
  augmented.topLeftCorner<kMpcStates, kMpcStates>() = m.a_continuous;
  augmented.block<kMpcStates, kMpcInputs>(0, kMpcStates) = m.b_continuous;
  augmented.block<kMpcStates, 3>(0, kMpcStates + kMpcInputs) = m.bd_continuous;
  const Eigen::Matrix<double, kAug, kAug> discrete = (augmented * c.prediction_step_s).exp();
  m.a = discrete.topLeftCorner<kMpcStates, kMpcStates>();
  m.b = discrete.block<kMpcStates, kMpcInputs>(0, kMpcStates);
  m.bd = discrete.block<kMpcStates, 3>(0, kMpcStates + kMpcInputs);
  return m;
}

Eigen::Matrix<double, kMpcStates, kMpcStates> SolveDiscreteRiccati(
    const MpcModel& model, const Eigen::Matrix<double, kMpcStates, kMpcStates>& q,
    const Eigen::Matrix<double, kMpcInputs, kMpcInputs>& r, int iterations) {
  const auto& a = model.a;
  const auto& b = model.b;
  Eigen::Matrix<double, kMpcStates, kMpcStates> p = q;
  for (int i = 0; i < iterations; ++i) {
    const Eigen::Matrix<double, kMpcInputs, kMpcStates> bpa = b.transpose() * p * a;
    const Eigen::Matrix<double, kMpcInputs, kMpcInputs> s = b.transpose() * p * b + r;
    p = a.transpose() * p * a - bpa.transpose() * s.ldlt().solve(bpa) + q;
    p = 0.5 * (p + p.transpose()).eval();  // keep it symmetric against round-off
  }
  return p;
}

namespace {

Eigen::VectorXd Repeat(const MpcInput& u, int n) {
  Eigen::VectorXd out(kMpcInputs * n);
  for (int k = 0; k < n; ++k) out.segment<kMpcInputs>(kMpcInputs * k) = u;
  return out;
}

}  // namespace

LinearMpc::LinearMpc(const MpcConfig& config)
    : horizon_(config.horizon_steps),
      model_(BuildMpcModel(config)),
      unconstrained_first_(config.unconstrained_first),
      qp_(Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1),
          Eigen::VectorXd::Ones(1)) {
  const int n = horizon_;
  const int nx = kMpcStates;
  const int nu = kMpcInputs;
  u_max_ << config.roll_max_deg * kDegToRad, config.pitch_max_deg * kDegToRad,
      config.thrust_max_m_s2 - kGravity;
  u_min_ << -config.roll_max_deg * kDegToRad, -config.pitch_max_deg * kDegToRad,
      config.thrust_min_m_s2 - kGravity;

  Eigen::Matrix<double, kMpcStates, 1> q_diag;
  q_diag << config.q_position, config.q_velocity, config.q_roll, config.q_pitch;
  const Eigen::Matrix<double, kMpcStates, kMpcStates> q = q_diag.asDiagonal();
  const Eigen::Matrix<double, kMpcInputs, kMpcInputs> r = config.r_input.asDiagonal();
  const Eigen::Matrix<double, kMpcInputs, kMpcInputs> r_delta = config.r_delta.asDiagonal();
  const Eigen::Matrix<double, kMpcStates, kMpcStates> p =
      SolveDiscreteRiccati(model_, q, r, config.riccati_iterations);
  lqr_gain_ = (model_.b.transpose() * p * model_.b + r)
                  .ldlt()
                  .solve(model_.b.transpose() * p * model_.a);

  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(nx * n, nx);
  Eigen::MatrixXd gamma = Eigen::MatrixXd::Zero(nx * n, nu * n);
  Eigen::MatrixXd lambda = Eigen::MatrixXd::Zero(nx * n, 3);
  Eigen::Matrix<double, kMpcStates, kMpcStates> a_power = model_.a;  // A^(k+1)
  Eigen::Matrix<double, kMpcStates, 3> bd_sum = model_.bd;          // sum_{i<=k} A^i Bd
  for (int k = 0; k < n; ++k) {
    phi.block(nx * k, 0, nx, nx) = a_power;
    lambda.block(nx * k, 0, nx, 3) = bd_sum;
    // x_{k+1} depends on u_j through A^(k-j) B; row block k is row block k-1 times A, plus B.
    if (k > 0) {
      gamma.block(nx * k, 0, nx, nu * k) = model_.a * gamma.block(nx * (k - 1), 0, nx, nu * k);
    }
    gamma.block(nx * k, nu * k, nx, nu) = model_.b;
    bd_sum = model_.a * bd_sum + model_.bd;
    a_power = model_.a * a_power;
  }

  Eigen::MatrixXd q_bar = Eigen::MatrixXd::Zero(nx * n, nx * n);  // blkdiag(Q, ..., Q, P)
  for (int k = 0; k < n; ++k) q_bar.block(nx * k, nx * k, nx, nx) = (k + 1 < n) ? q : p;
  Eigen::MatrixXd r_bar = Eigen::MatrixXd::Zero(nu * n, nu * n);   // blkdiag(R, ...)
  Eigen::MatrixXd rd_bar = Eigen::MatrixXd::Zero(nu * n, nu * n);  // blkdiag(Rdelta, ...)
  // D U - E u_prev = [u_0 - u_prev; u_1 - u_0; ...].
  Eigen::MatrixXd difference = Eigen::MatrixXd::Identity(nu * n, nu * n);
  for (int k = 0; k < n; ++k) {
    r_bar.block(nu * k, nu * k, nu, nu) = r;
    rd_bar.block(nu * k, nu * k, nu, nu) = r_delta;
    if (k > 0) difference.block(nu * k, nu * (k - 1), nu, nu) = -Eigen::MatrixXd::Identity(nu, nu);
  }

  // J = |X - X_ref|^2_Qbar + |U - U_ref|^2_Rbar + |D U - E u_prev|^2_Rdbar = 0.5 U'HU + g'U + c.
  hessian_ = 2.0 * (gamma.transpose() * q_bar * gamma + r_bar +
                    difference.transpose() * rd_bar * difference);
  const Eigen::MatrixXd gq = 2.0 * gamma.transpose() * q_bar;
  gradient_x0_ = gq * phi;
  gradient_d_ = gq * lambda;
  gradient_x_ref_ = -gq;
  gradient_u_ref_ = -2.0 * r_bar;
  gradient_u_prev_ = -2.0 * (difference.transpose() * rd_bar).leftCols(nu);
  hessian_ = 0.5 * (hessian_ + hessian_.transpose()).eval();
  hessian_llt_.compute(hessian_);
  DVE_DEMAND(hessian_llt_.info() == Eigen::Success);  // R > 0 is validated, so H > 0

  const Eigen::VectorXd lower = Repeat(u_min_, n);
  const Eigen::VectorXd upper = Repeat(u_max_, n);
  qp_ = BoxQp(hessian_, lower, upper, 0.5 * (upper - lower));
  last_plan_ = Eigen::VectorXd::Zero(nu * n);
}

Eigen::VectorXd LinearMpc::Gradient(const MpcProblem& problem) const {
  const int n = horizon_;
  DVE_DEMAND(static_cast<int>(problem.x_ref.size()) == n);
  DVE_DEMAND(static_cast<int>(problem.u_ref.size()) == n);
  Eigen::VectorXd x_ref(kMpcStates * n);
  Eigen::VectorXd u_ref(kMpcInputs * n);
  for (int k = 0; k < n; ++k) {
    x_ref.segment<kMpcStates>(kMpcStates * k) = problem.x_ref[k];
    u_ref.segment<kMpcInputs>(kMpcInputs * k) = problem.u_ref[k];
  }
  return gradient_x0_ * problem.x0 + gradient_d_ * problem.disturbance +
         gradient_x_ref_ * x_ref + gradient_u_ref_ * u_ref + gradient_u_prev_ * problem.u_previous;
}

Eigen::VectorXd LinearMpc::SolveUnconstrained(const MpcProblem& problem) const {
  return -hessian_llt_.solve(Gradient(problem));
}

MpcSolution LinearMpc::Solve(const MpcProblem& problem) {
  const int nu = kMpcInputs;
  const int n = horizon_;
  Eigen::VectorXd start(nu * n);
  start.head(nu * (n - 1)) = last_plan_.tail(nu * (n - 1));
  start.tail(nu) = last_plan_.tail(nu);

  const Eigen::VectorXd gradient = Gradient(problem);
  MpcSolution solution;
  if (unconstrained_first_) {
    Eigen::VectorXd u = -hessian_llt_.solve(gradient);
    if (u.allFinite() && (u.array() >= qp_.lower().array()).all() &&
        (u.array() <= qp_.upper().array()).all()) {
      solution.closed_form = true;
      solution.plan = std::move(u);
      solution.u0 = solution.plan.head<kMpcInputs>();
      last_plan_ = solution.plan;
      return solution;
    }
    if (u.allFinite()) start = u;  // BoxQp clamps it into the box
  }
  const BoxQpResult qp = qp_.Solve(gradient, start);
  solution.qp_termination_type = qp.termination_type;
  solution.qp_iterations = qp.iterations;
  if (qp.success && qp.x.allFinite()) {
    solution.plan = qp.x;
    solution.u0 = qp.x.head<kMpcInputs>();
  } else {
    solution.used_fallback = true;
    MpcInput u = problem.u_ref.front() + lqr_gain_ * (problem.x_ref.front() - problem.x0);
    if (!u.allFinite()) u = problem.u_ref.front();  // a non-finite state: hold steady state
    if (!u.allFinite()) u.setZero();
    solution.u0 = u.cwiseMax(u_min_).cwiseMin(u_max_);
    solution.plan = Repeat(solution.u0, n);
  }
  last_plan_ = solution.plan;
  return solution;
}

}  // namespace dve
