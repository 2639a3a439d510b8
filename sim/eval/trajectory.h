#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <istream>
#include <string>
#include <vector>

#include "estimator/core/time.h"

/// Stamped pose trajectories as the evaluation reads them from any source (the harness's own
/// runs, TUM RGB-D, EuRoC, other estimators).
///
/// Frames: each pose is X_WB, the body (or camera) frame B of whatever the file tracks in that
/// file's world frame W. Two trajectories have different W until they are aligned.
namespace dve::eval {

struct StampedPose {
  TimeNs t = 0;                                            ///< timestamp [ns]
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();          ///< position [m]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< attitude (Hamilton, unit)
};

using Trajectory = std::vector<StampedPose>;

/// File layouts the evaluation reads.
enum class TrajectoryFormat {
  kTum,    ///< "t x y z qx qy qz qw", t in seconds, space separated, '#' comments
  kEuroc,  ///< EuRoC ground-truth CSV: "t_ns, x, y, z, qw, qx, qy, qz[, ...]", '#' header
};

/// Parses "tum" or "euroc"; throws std::invalid_argument naming the value otherwise.
TrajectoryFormat ParseTrajectoryFormat(const std::string& name);

/// Reads a trajectory file. Throws std::runtime_error naming the file and line for a missing
/// file, a row with the wrong number of columns, a value that is not a finite number, a
/// quaternion far from unit norm (|1 - |q|| > 1e-3; closer ones are normalised), a timestamp
/// earlier than the one before, or a file with no poses.
Trajectory ReadTrajectory(const std::string& path, TrajectoryFormat format);

/// As ReadTrajectory, from a stream; `source` names it in messages ("source:line: ...").
Trajectory ParseTrajectory(std::istream& in, const std::string& source, TrajectoryFormat format);

/// Writes a trajectory in TUM format (seconds with nanosecond resolution, 9 significant digits
/// for positions and quaternions), readable by evo and the TUM tools.
void WriteTumTrajectory(const Trajectory& trajectory, const std::string& path);

/// Length of the path through the positions [m].
double PathLength(const Trajectory& trajectory);

}  // namespace dve::eval
