#pragma once

#include <Eigen/Core>
#include <functional>

namespace dve::testing {

/// Central-difference Jacobian of f: R^n -> R^m at x, with step h. The truncation error is
/// O(h^2 f'''), the rounding error O(eps |f| / h); h = 1e-6 balances them near 1e-10 for
/// functions of order one.
inline Eigen::MatrixXd NumericJacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    double h = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (int i = 0; i < x.size(); ++i) {
    Eigen::VectorXd plus = x, minus = x;
    plus[i] += h;
    minus[i] -= h;
    J.col(i) = (f(plus) - f(minus)) / (2.0 * h);
  }
  return J;
}

/// Largest absolute difference relative to max(1, |expected|_max), the "1e-6 relative" measure
/// the Jacobian tests use.
inline double RelativeError(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
  const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
  return (actual - expected).cwiseAbs().maxCoeff() / scale;
}

}  // namespace dve::testing
