#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dve::eval {

/// How an estimate is brought into the ground truth's world frame before absolute errors.
enum class Alignment {
  kNone,    ///< identity: both trajectories share W (the harness's own closed-loop runs)
  kSe3,     ///< rotation + translation (Umeyama / Horn), as evo -a and the TUM tools
  kSim3,    ///< rotation + translation + scale (Umeyama), as evo -as
  kPosYaw,  ///< yaw + translation (4-DoF), as rpg_trajectory_evaluation's posyaw for VIO
};

/// Parses "none", "se3", "sim3" or "posyaw"; throws std::invalid_argument otherwise.
Alignment ParseAlignment(const std::string& name);
const char* AlignmentName(Alignment alignment);

/// The similarity transform from the estimate's world frame to the ground truth's:
/// p_gt ~= scale * R * p_est + t.
struct SimilarityTransform {
  double scale = 1.0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  Eigen::Vector3d Apply(const Eigen::Vector3d& p) const { return scale * (R * p) + t; }
};

/// The least-squares alignment of matched positions p_est[i] -> p_gt[i] [m]. Throws
/// std::invalid_argument when the positions are too few or degenerate for the requested
/// alignment (fewer than 3 points, or all on a line for se3/sim3, or all at one point).
SimilarityTransform Align(const std::vector<Eigen::Vector3d>& p_est,
                          const std::vector<Eigen::Vector3d>& p_gt, Alignment alignment);

}  // namespace dve::eval
