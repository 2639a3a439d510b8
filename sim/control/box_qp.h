#pragma once

#include <Eigen/Core>
#include <memory>

namespace dve {

/// Outcome of one box-constrained QP solve.
struct BoxQpResult {
  Eigen::VectorXd x;          ///< minimiser (on failure: the best point the solver found)
  bool success = false;       ///< the solver reported convergence
  int termination_type = 0;   ///< ALGLIB's completion code (> 0 success, < 0 failure)
  int iterations = 0;         ///< ALGLIB's inner iteration count
};

/// min_x 0.5 x' H x + g' x  subject to  lower <= x <= upper, with a fixed Hessian and bounds
/// and a gradient that changes every solve (the shape of a condensed MPC). Solved by ALGLIB's
/// QuickQP (Debian libalglib-dev); this class only adapts types and keeps the solver state
/// between solves.
class BoxQp {
 public:
  /// `hessian` symmetric positive definite; `scale` the typical magnitude of each variable
  /// (ALGLIB's stopping tests are scale dependent).
  BoxQp(const Eigen::MatrixXd& hessian, const Eigen::VectorXd& lower,
        const Eigen::VectorXd& upper, const Eigen::VectorXd& scale);
  ~BoxQp();
  BoxQp(BoxQp&&) noexcept;
  BoxQp& operator=(BoxQp&&) noexcept;

  /// Solves for `gradient`, starting from `start` (clamped into the box).
  BoxQpResult Solve(const Eigen::VectorXd& gradient, const Eigen::VectorXd& start) const;

  int size() const { return static_cast<int>(lower_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

 private:
  struct Solver;  // ALGLIB state, kept out of this header
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  std::unique_ptr<Solver> solver_;
};

}  // namespace dve
