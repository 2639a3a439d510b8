#include "sim/eval/alignment.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>

namespace dve::eval {
namespace {

// Singular values of the cross-covariance below this fraction of the largest mean the points
// do not pin the rotation down (evo refuses the same case).
constexpr double kDegenerateRatio = 1e-12;

}  // namespace

Alignment ParseAlignment(const std::string& name) {
  if (name == "none") return Alignment::kNone;
  if (name == "se3") return Alignment::kSe3;
  if (name == "sim3") return Alignment::kSim3;
  if (name == "posyaw") return Alignment::kPosYaw;
  throw std::invalid_argument("unknown alignment '" + name + "' (use none, se3, sim3 or posyaw)");
}

const char* AlignmentName(Alignment alignment) {
  switch (alignment) {
    case Alignment::kNone: return "none";
    case Alignment::kSe3: return "se3";
    case Alignment::kSim3: return "sim3";
    case Alignment::kPosYaw: return "posyaw";
  }
  return "?";
}

SimilarityTransform Align(const std::vector<Eigen::Vector3d>& p_est,
                          const std::vector<Eigen::Vector3d>& p_gt, Alignment alignment) {
  if (p_est.size() != p_gt.size()) {
    throw std::invalid_argument("alignment: the two position lists differ in length");
  }
  if (alignment == Alignment::kNone) return {};
  const std::size_t n = p_est.size();
  if (n < 3) throw std::invalid_argument("alignment: needs at least 3 matched poses");

  Eigen::Vector3d mean_est = Eigen::Vector3d::Zero(), mean_gt = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    mean_est += p_est[i];
    mean_gt += p_gt[i];
  }
  mean_est /= double(n);
  mean_gt /= double(n);

  // cross_covariance = (1/n) sum (gt_i - mean_gt)(est_i - mean_est)^T
  Eigen::Matrix3d cross_covariance = Eigen::Matrix3d::Zero();
  double variance_est = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d_est = p_est[i] - mean_est;
    cross_covariance += (p_gt[i] - mean_gt) * d_est.transpose();
    variance_est += d_est.squaredNorm();
  }
  cross_covariance /= double(n);
  variance_est /= double(n);

  SimilarityTransform transform;
  if (alignment == Alignment::kPosYaw) {
    // Maximise sum gt_i . Rz(theta) est_i over theta: with C = cross_covariance^T,
    // theta = atan2(C01 - C10, C00 + C11).
    const Eigen::Matrix3d C = cross_covariance.transpose();
    const double sin_part = C(0, 1) - C(1, 0), cos_part = C(0, 0) + C(1, 1);
    if (std::hypot(sin_part, cos_part) == 0.0) {
      throw std::invalid_argument("alignment: positions do not determine a yaw");
    }
    const double theta = std::atan2(sin_part, cos_part);
    transform.R = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross_covariance,
                                               Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d singular = svd.singularValues();
    if (singular(1) <= kDegenerateRatio * singular(0)) {
      throw std::invalid_argument("alignment: positions are degenerate (on a line or a point)");
    }
    Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
    if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;
    transform.R = svd.matrixU() * S * svd.matrixV().transpose();
    if (alignment == Alignment::kSim3) {
      transform.scale = (singular.asDiagonal() * S).trace() / variance_est;
    }
  }
  transform.t = mean_gt - transform.scale * transform.R * mean_est;
  return transform;
}

}  // namespace dve::eval
