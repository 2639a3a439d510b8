#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/eval/metrics.h"

/// Normalised estimation error squared of an estimate that reports its covariance: the
/// consistency check of a filter (a consistent 3-DoF estimate averages NEES = 3).
namespace dve::eval {

/// The covariance an estimator reported with one pose.
struct PoseCovariance {
  Eigen::Matrix3d position_W = Eigen::Matrix3d::Identity();  ///< of p_WB, in W [m^2]
  /// Of the attitude error dtheta with q_true = q_est * Exp(dtheta), in B [rad^2].
  Eigen::Matrix3d attitude_B = Eigen::Matrix3d::Identity();
};

struct NeesSeries {
  std::vector<double> position;  ///< e_p^T P_p^-1 e_p per pose, e_p = p_est - p_true
  std::vector<double> attitude;  ///< dtheta^T P_theta^-1 dtheta per pose
  double mean_position = 0.0;
  double mean_attitude = 0.0;
};

/// NEES of `matched.est` against `matched.gt`, both in the same world frame (no alignment: an
/// aligned estimate is no longer what the covariance describes). `covariances[i]` belongs to
/// matched.est[i]. Throws std::invalid_argument when the sizes differ or a covariance is not
/// positive definite.
NeesSeries ComputeNees(const MatchedTrajectories& matched,
                       const std::vector<PoseCovariance>& covariances);

}  // namespace dve::eval
