#include "sim/control/box_qp.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

namespace dve {
namespace {

// A fixed, well-conditioned positive definite Hessian of the MPC's size (60 variables).
Eigen::MatrixXd TestHessian(int n) {
  Eigen::MatrixXd m(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) m(r, c) = std::sin(0.7 * r + 1.3 * c) + (r == c ? 3.0 : 0.0);
  }
  return m.transpose() * m + Eigen::MatrixXd::Identity(n, n);
}

Eigen::VectorXd TestGradient(int n, double size) {
  Eigen::VectorXd g(n);
  for (int i = 0; i < n; ++i) g[i] = size * std::cos(2.1 * i + 0.4);
  return g;
}

TEST(BoxQpTest, EqualsTheUnconstrainedMinimiserWhenNoBoundIsActive) {
  const int n = 60;
  const Eigen::MatrixXd h = TestHessian(n);
  const BoxQp qp(h, Eigen::VectorXd::Constant(n, -10.0), Eigen::VectorXd::Constant(n, 10.0),
                 Eigen::VectorXd::Ones(n));
  const Eigen::VectorXd g = TestGradient(n, 1.0);
  const Eigen::VectorXd expected = -h.llt().solve(g);
  ASSERT_LT(expected.cwiseAbs().maxCoeff(), 10.0);  // the bounds are indeed inactive
  const BoxQpResult result = qp.Solve(g, Eigen::VectorXd::Zero(n));
  EXPECT_TRUE(result.success);
  // 1e-9: far below the MPC's 1e-6 requirement; the solver's Newton phase is exact up to the
  // round-off of a 60 x 60 Cholesky solve (condition number ~1e3).
  EXPECT_LT((result.x - expected).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(BoxQpTest, ActiveBoundsAreRespectedAndTheKktConditionsHold) {
  const int n = 60;
  const Eigen::MatrixXd h = TestHessian(n);
  const Eigen::VectorXd lower = Eigen::VectorXd::Constant(n, -0.4);
  const Eigen::VectorXd upper = Eigen::VectorXd::Constant(n, 0.4);
  const BoxQp qp(h, lower, upper, Eigen::VectorXd::Constant(n, 0.4));
  const Eigen::VectorXd g = TestGradient(n, 50.0);
  ASSERT_GT((-h.llt().solve(g)).cwiseAbs().maxCoeff(), 0.4);  // bounds must bind
  const BoxQpResult result = qp.Solve(g, Eigen::VectorXd::Zero(n));
  ASSERT_TRUE(result.success);
  const Eigen::VectorXd gradient = h * result.x + g;
  int active = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_GE(result.x[i], lower[i]);
    EXPECT_LE(result.x[i], upper[i]);
    // KKT: zero gradient where free; pushing outwards where on a bound. 1e-7 relative to the
    // gradient scale 50 is the solver's stopping accuracy with margin.
    if (result.x[i] <= lower[i] + 1e-12) {
      ++active;
      EXPECT_GT(gradient[i], -1e-7) << i;
    } else if (result.x[i] >= upper[i] - 1e-12) {
      ++active;
      EXPECT_LT(gradient[i], 1e-7) << i;
    } else {
      EXPECT_NEAR(gradient[i], 0.0, 1e-7) << i;
    }
  }
  EXPECT_GT(active, 0);
}

TEST(BoxQpTest, ANonFiniteGradientIsAFailureNotACrash) {
  const int n = 6;
  const BoxQp qp(TestHessian(n), Eigen::VectorXd::Constant(n, -1.0),
                 Eigen::VectorXd::Constant(n, 1.0), Eigen::VectorXd::Ones(n));
  Eigen::VectorXd g = TestGradient(n, 1.0);
  g[2] = std::nan("");
  const BoxQpResult result = qp.Solve(g, Eigen::VectorXd::Zero(n));
  EXPECT_FALSE(result.success);
}

}  // namespace
}  // namespace dve
