#include "sim/eval/nees.h"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <string>

#include "estimator/core/so3.h"

namespace dve::eval {
namespace {

double Mahalanobis(const Eigen::Vector3d& error, const Eigen::Matrix3d& covariance,
                   std::size_t index, const char* what) {
  const Eigen::LLT<Eigen::Matrix3d> llt(covariance);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument(std::string("NEES: ") + what + " covariance of pose " +
                                std::to_string(index) + " is not positive definite");
  }
  return error.dot(llt.solve(error));
}

double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return values.empty() ? 0.0 : sum / double(values.size());
}

}  // namespace

NeesSeries ComputeNees(const MatchedTrajectories& matched,
                       const std::vector<PoseCovariance>& covariances) {
  if (covariances.size() != matched.est.size() || matched.gt.size() != matched.est.size()) {
    throw std::invalid_argument("NEES: one covariance per matched pose is needed");
  }
  NeesSeries nees;
  for (std::size_t i = 0; i < covariances.size(); ++i) {
    const Eigen::Vector3d e_p = matched.est[i].p_WB - matched.gt[i].p_WB;
    const Eigen::Vector3d e_theta = so3::BoxMinus(matched.gt[i].q_WB, matched.est[i].q_WB);
    nees.position.push_back(Mahalanobis(e_p, covariances[i].position_W, i, "position"));
    nees.attitude.push_back(Mahalanobis(e_theta, covariances[i].attitude_B, i, "attitude"));
  }
  nees.mean_position = Mean(nees.position);
  nees.mean_attitude = Mean(nees.attitude);
  return nees;
}

}  // namespace dve::eval
