#include "sim/control/linear_mpc.h"

#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>

namespace dve {
namespace {

// ALGLIB on every solve, so the tests below exercise the QP solver itself.
MpcConfig AlglibEveryTick() {
  MpcConfig config;
  config.unconstrained_first = false;
  return config;
}

// Hover at `target` as the MPC problem: every steady state is the target at rest.
MpcProblem HoverProblem(const LinearMpc& mpc, const MpcState& x0, const Eigen::Vector3d& target) {
  MpcProblem p;
  p.x0 = x0;
  MpcState x_ref = MpcState::Zero();
  x_ref.head<3>() = target;
  p.x_ref.assign(mpc.horizon(), x_ref);
  p.u_ref.assign(mpc.horizon(), MpcInput::Zero());
  return p;
}

TEST(LinearMpcTest, DiscreteModelMatchesIntegratingTheContinuousOne) {
  const MpcConfig config;
  const MpcModel m = BuildMpcModel(config);
  MpcState x0;
  x0 << 0.1, -0.2, 0.3, 0.5, -0.4, 0.2, 0.05, -0.08;
  const MpcInput u(0.1, -0.05, 1.5);
  const Eigen::Vector3d d(0.2, -0.1, 0.3);
  // RK4 of x' = A x + B u + Bd d over one prediction step in 1000 substeps: its error
  // (~h^4 |A|^5 with h = 1e-4 s) is far below the 1e-10 tolerance.
  const int steps = 1000;
  const double h = config.prediction_step_s / steps;
  auto f = [&](const MpcState& x) -> MpcState {
    return m.a_continuous * x + m.b_continuous * u + m.bd_continuous * d;
  };
  MpcState x = x0;
  for (int i = 0; i < steps; ++i) {
    const MpcState k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                   k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_LT((m.a * x0 + m.b * u + m.bd * d - x).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(LinearMpcTest, TerminalCostSolvesTheDiscreteRiccatiEquation) {
  const MpcConfig config;
  const MpcModel m = BuildMpcModel(config);
  Eigen::Matrix<double, kMpcStates, 1> q_diag;
  q_diag << config.q_position, config.q_velocity, config.q_roll, config.q_pitch;
  const Eigen::Matrix<double, kMpcStates, kMpcStates> q = q_diag.asDiagonal();
  const Eigen::Matrix3d r = config.r_input.asDiagonal();
  const auto p = SolveDiscreteRiccati(m, q, r, config.riccati_iterations);
  const auto residual = m.a.transpose() * p * m.a -
                        m.a.transpose() * p * m.b *
                            (m.b.transpose() * p * m.b + r).inverse() * m.b.transpose() * p * m.a +
                        q - p;
  // Relative residual 1e-9: 1000 iterations converge geometrically at the closed-loop rate.
  EXPECT_LT(residual.cwiseAbs().maxCoeff() / p.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(LinearMpcTest, QpEqualsTheUnconstrainedSolutionWhenNoBoundIsActive) {
  LinearMpc mpc{AlglibEveryTick()};
  MpcState x0 = MpcState::Zero();
  x0.head<3>() = Eigen::Vector3d(0.05, -0.03, 0.98);
  MpcProblem problem = HoverProblem(mpc, x0, Eigen::Vector3d(0, 0, 1));
  problem.disturbance = Eigen::Vector3d(0.1, 0.0, -0.2);
  const Eigen::VectorXd unconstrained = mpc.SolveUnconstrained(problem);
  const Eigen::VectorXd lower = mpc.u_min().replicate(mpc.horizon(), 1);
  const Eigen::VectorXd upper = mpc.u_max().replicate(mpc.horizon(), 1);
  ASSERT_GT((unconstrained - lower).minCoeff(), 1e-3);  // no bound is near
  ASSERT_GT((upper - unconstrained).minCoeff(), 1e-3);
  const MpcSolution solution = mpc.Solve(problem);
  EXPECT_FALSE(solution.used_fallback);
  EXPECT_FALSE(solution.closed_form);
  // The requirement: equal to 1e-6.
  EXPECT_LT((solution.plan - unconstrained).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(LinearMpcTest, ClosedFormIsUsedExactlyWhenItSatisfiesTheBounds) {
  LinearMpc mpc{MpcConfig{}};
  MpcState near = MpcState::Zero();
  near.head<3>() = Eigen::Vector3d(0.05, -0.03, 0.98);
  const MpcProblem easy = HoverProblem(mpc, near, Eigen::Vector3d(0, 0, 1));
  const MpcSolution easy_solution = mpc.Solve(easy);
  EXPECT_TRUE(easy_solution.closed_form);
  // Same minimiser as the unconstrained solve, up to the round-off of one Cholesky solve.
  EXPECT_LT((easy_solution.plan - mpc.SolveUnconstrained(easy)).cwiseAbs().maxCoeff(), 1e-12);

  MpcState far = MpcState::Zero();
  far.head<3>() = Eigen::Vector3d(-4.0, 3.0, -2.0);
  const MpcSolution hard_solution = mpc.Solve(HoverProblem(mpc, far, Eigen::Vector3d(0, 0, 1)));
  EXPECT_FALSE(hard_solution.closed_form);
  EXPECT_FALSE(hard_solution.used_fallback);
  EXPECT_TRUE((hard_solution.plan.array() <=
               mpc.u_max().replicate(mpc.horizon(), 1).array()).all());
}

TEST(LinearMpcTest, QpRespectsEveryBoundWhenOneIsActive) {
  LinearMpc mpc{AlglibEveryTick()};
  MpcState x0 = MpcState::Zero();
  x0.head<3>() = Eigen::Vector3d(-4.0, 3.0, -2.0);  // far from the target: tilt and thrust bind
  const MpcProblem problem = HoverProblem(mpc, x0, Eigen::Vector3d(0, 0, 1));
  const Eigen::VectorXd unconstrained = mpc.SolveUnconstrained(problem);
  const Eigen::VectorXd lower = mpc.u_min().replicate(mpc.horizon(), 1);
  const Eigen::VectorXd upper = mpc.u_max().replicate(mpc.horizon(), 1);
  ASSERT_TRUE((unconstrained.array() > upper.array()).any() ||
              (unconstrained.array() < lower.array()).any());
  const MpcSolution solution = mpc.Solve(problem);
  EXPECT_FALSE(solution.used_fallback);
  EXPECT_TRUE((solution.plan.array() >= lower.array()).all());
  EXPECT_TRUE((solution.plan.array() <= upper.array()).all());
  // Optimal under the bounds: the projected gradient vanishes (KKT). Tolerance: ALGLIB's
  // stopping accuracy (EpsG 1e-12 on the scaled gradient) with the Hessian's scale ~1e4.
  const Eigen::VectorXd gradient = mpc.hessian() * solution.plan + mpc.Gradient(problem);
  int active = 0;
  for (Eigen::Index i = 0; i < gradient.size(); ++i) {
    if (solution.plan[i] <= lower[i] + 1e-12) {
      ++active;
      EXPECT_GT(gradient[i], -1e-6);
    } else if (solution.plan[i] >= upper[i] - 1e-12) {
      ++active;
      EXPECT_LT(gradient[i], 1e-6);
    } else {
      EXPECT_NEAR(gradient[i], 0.0, 1e-6);
    }
  }
  EXPECT_GT(active, 0);
}

TEST(LinearMpcTest, FallsBackToLqrWhenTheQpFails) {
  LinearMpc mpc{AlglibEveryTick()};
  MpcState x0 = MpcState::Zero();
  x0[0] = std::nan("");  // a diverged state estimate
  const MpcSolution solution = mpc.Solve(HoverProblem(mpc, x0, Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(solution.used_fallback);
  EXPECT_TRUE(solution.u0.allFinite());
  EXPECT_TRUE((solution.u0.array() >= mpc.u_min().array()).all());
  EXPECT_TRUE((solution.u0.array() <= mpc.u_max().array()).all());
}

TEST(LinearMpcTest, DrivesItsOwnModelToTheTarget) {
  const MpcConfig config = AlglibEveryTick();
  LinearMpc mpc(config);
  const MpcModel m = BuildMpcModel(config);
  // The model at the 100 Hz control rate.
  constexpr int kAug = kMpcStates + kMpcInputs;
  Eigen::Matrix<double, kAug, kAug> aug = Eigen::Matrix<double, kAug, kAug>::Zero();
  aug.topLeftCorner<kMpcStates, kMpcStates>() = m.a_continuous;
  aug.topRightCorner<kMpcStates, kMpcInputs>() = m.b_continuous;
  const Eigen::Matrix<double, kAug, kAug> step = (aug * 0.01).exp();
  MpcState x = MpcState::Zero();
  const Eigen::Vector3d target(1.0, -0.5, 1.0);
  MpcInput u_prev = MpcInput::Zero();
  for (int k = 0; k < 800; ++k) {
    MpcProblem problem = HoverProblem(mpc, x, target);
    problem.u_previous = u_prev;
    const MpcSolution s = mpc.Solve(problem);
    ASSERT_FALSE(s.used_fallback);
    u_prev = s.u0;
    x = step.topLeftCorner<kMpcStates, kMpcStates>() * x +
        step.topRightCorner<kMpcStates, kMpcInputs>() * s.u0;
  }
  // 8 s after a 1.2 m step: the closed loop's slowest pole (~1 s) has decayed by e^-8.
  EXPECT_LT((x.head<3>() - target).norm(), 1e-3);
}

}  // namespace
}  // namespace dve
