#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "sim/eval/alignment.h"
#include "sim/eval/association.h"
#include "sim/eval/trajectory.h"

/// Trajectory error metrics with the definitions of the tools the field trusts: ATE as evo and
/// the TUM benchmark compute it, relative error and posyaw as rpg_trajectory_evaluation does.
namespace dve::eval {

/// Summary of a list of non-negative errors. std is the population standard deviation and the
/// median averages the two middle values for an even count (numpy's conventions, as evo, the
/// TUM tools and rpg use).
struct ErrorStatistics {
  std::size_t count = 0;
  double rmse = 0.0, mean = 0.0, median = 0.0, std = 0.0, min = 0.0, max = 0.0;
};
ErrorStatistics Summarize(std::vector<double> values);

/// The ground truth and estimate poses of the associated pairs, in time order.
struct MatchedTrajectories {
  Trajectory gt;
  Trajectory est;
};
MatchedTrajectories Match(const Trajectory& gt, const Trajectory& est,
                          const std::vector<AssociatedPair>& pairs);

/// Error of the aligned estimate at one matched time, p_est' - p_gt in W of the ground truth [m].
struct AxisError {
  TimeNs t = 0;
  Eigen::Vector3d error_W = Eigen::Vector3d::Zero();
};

/// Absolute trajectory error after alignment.
struct AbsoluteError {
  SimilarityTransform transform;   ///< estimate world -> ground-truth world
  ErrorStatistics translation_m;   ///< |p_gt - (s R p_est + t)| [m]
  ErrorStatistics rotation_deg;    ///< angle of R_gt^T (R R_est) [deg]
  std::vector<AxisError> per_axis; ///< signed error per axis over time
};
AbsoluteError ComputeAbsoluteError(const MatchedTrajectories& matched, Alignment alignment);

/// Relative error over sub-trajectories of one length, rpg_trajectory_evaluation style.
struct RelativeError {
  double length_m = 0.0;               ///< sub-trajectory length L [m]
  ErrorStatistics translation_m;       ///< |t(E)| [m]
  ErrorStatistics translation_percent; ///< |t(E)| / L * 100
  ErrorStatistics rotation_deg;        ///< angle of E [deg]
  ErrorStatistics yaw_deg;             ///< |yaw| of E expressed in the world [deg]
  ErrorStatistics gravity_deg;         ///< sqrt(roll^2 + pitch^2) of E in the world [deg]
};

/// rpg's default sub-trajectory lengths: 10, 20, 30, 40 and 50 % of the total ground-truth path
/// length, each truncated to centimetres [m].
std::vector<double> DefaultRelativeLengths(double gt_path_length_m);

/// For every start pose i, the pose j >= i whose travelled ground-truth distance is closest to
/// d_i + L (accepted within 0.2 L); E = (T_gt,i^-1 T_gt,j)^-1 (T_est,i^-1 T_est,j), with the
/// estimate's relative translation multiplied by `scale` (the sim3 scale, else 1). A length
/// that no pair reaches gives count 0.
std::vector<RelativeError> ComputeRelativeErrors(const MatchedTrajectories& matched,
                                                 const std::vector<double>& lengths_m,
                                                 double scale = 1.0);

/// Final drift: the aligned estimate's position error at the last matched pose, also as a
/// percentage of the ground-truth distance travelled over the matched poses.
struct FinalDrift {
  double distance_travelled_m = 0.0;
  double final_error_m = 0.0;
  double final_error_percent = 0.0;
};
FinalDrift ComputeFinalDrift(const MatchedTrajectories& matched,
                             const SimilarityTransform& transform);

}  // namespace dve::eval
