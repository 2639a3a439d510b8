#include "sim/control/box_qp.h"

#include <libalglib/optimization.h>

#include "estimator/core/assert.h"

namespace dve {
namespace {

alglib::real_1d_array ToAlglib(const Eigen::VectorXd& v) {
  alglib::real_1d_array a;
  a.setcontent(v.size(), v.data());
  return a;
}

}  // namespace

struct BoxQp::Solver {
  alglib::minqpstate state;
};

BoxQp::BoxQp(const Eigen::MatrixXd& hessian, const Eigen::VectorXd& lower,
             const Eigen::VectorXd& upper, const Eigen::VectorXd& scale)
    : lower_(lower), upper_(upper), solver_(std::make_unique<Solver>()) {
  const Eigen::Index n = lower.size();
  DVE_DEMAND(n > 0 && upper.size() == n && scale.size() == n);
  DVE_DEMAND(hessian.rows() == n && hessian.cols() == n);
  DVE_DEMAND((lower.array() <= upper.array()).all() && (scale.array() > 0.0).all());

  alglib::real_2d_array h;
  h.setlength(n, n);
  for (Eigen::Index r = 0; r < n; ++r) {
    for (Eigen::Index c = 0; c < n; ++c) h[r][c] = hessian(r, c);
  }
  alglib::minqpcreate(n, solver_->state);
  alglib::minqpsetquadraticterm(solver_->state, h, /*isupper=*/true);
  alglib::minqpsetbc(solver_->state, ToAlglib(lower), ToAlglib(upper));
  alglib::minqpsetscale(solver_->state, ToAlglib(scale));
  // QuickQP with its Newton phase: for a positive definite dense problem with no active bound
  // the Newton step lands on the unconstrained minimiser exactly. EpsG bounds the scaled
  // projected gradient; 1e-12 is far below any tolerance the controller needs.
  alglib::minqpsetalgoquickqp(solver_->state, /*epsg=*/1e-12, /*epsf=*/0.0, /*epsx=*/0.0,
                              /*maxouterits=*/0, /*usenewton=*/true);
}

BoxQp::~BoxQp() = default;
BoxQp::BoxQp(BoxQp&&) noexcept = default;
BoxQp& BoxQp::operator=(BoxQp&&) noexcept = default;

BoxQpResult BoxQp::Solve(const Eigen::VectorXd& gradient, const Eigen::VectorXd& start) const {
  DVE_DEMAND(gradient.size() == lower_.size() && start.size() == lower_.size());
  const Eigen::VectorXd clamped = start.cwiseMax(lower_).cwiseMin(upper_);
  BoxQpResult result;
  alglib::real_1d_array x;
  alglib::minqpreport report;
  try {
    alglib::minqpsetlinearterm(solver_->state, ToAlglib(gradient));
    alglib::minqpsetstartingpoint(solver_->state, ToAlglib(clamped));
    alglib::minqpoptimize(solver_->state);
    alglib::minqpresults(solver_->state, x, report);
  } catch (const alglib::ap_error&) {
    // ALGLIB rejects non-finite input by throwing; to the controller that is a failed solve.
    result.x = clamped;
    return result;
  }
  result.termination_type = static_cast<int>(report.terminationtype);
  result.iterations = static_cast<int>(report.inneriterationscount);
  result.success = report.terminationtype > 0;
  result.x.resize(lower_.size());
  for (Eigen::Index i = 0; i < lower_.size(); ++i) result.x[i] = x[i];
  return result;
}

}  // namespace dve
