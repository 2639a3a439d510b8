#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "sim/scenario/reference_config.h"

namespace dve {

/// Kinematic truth of a body moved along a prescribed path, from the path's analytic time
/// derivatives (no finite differences), so IMU truth is exact.
struct KinematicSample {
  double t_s = 0.0;                                          ///< time on the path [s]
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();            ///< position of B in W [m]
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();          ///< velocity, in W [m/s]
  Eigen::Vector3d a_WB_W = Eigen::Vector3d::Zero();          ///< acceleration, in W [m/s^2]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< attitude (Hamilton)
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();          ///< angular velocity, in B [rad/s]
  Eigen::Vector3d dw_WB_B = Eigen::Vector3d::Zero();         ///< its derivative, in B [rad/s^2]
};

/// Clamped cubic spline of one coordinate over increasing knot times: C2, with the given first
/// derivative at both ends.
class CubicSpline {
 public:
  CubicSpline(std::vector<double> knots_s, std::vector<double> values, double start_slope,
              double end_slope);
  /// Value, first and second derivative at t (clamped to the knot range).
  void Evaluate(double t, double& value, double& slope, double& curvature) const;

 private:
  std::vector<double> knots_, values_, second_;
};

/// The hand-held sensor path of HandheldPathConfig: a spline through the waypoints (position and
/// yaw), timed by chord length over walking speed, speeding up from rest and slowing down to
/// rest smoothly, plus gait bobbing, sway and wobbles that fade in and out with the speed.
/// R_WB = Rz(yaw) Ry(pitch) Rx(roll). Before 0 and after duration_s() the body rests.
class HandheldPath {
 public:
  explicit HandheldPath(const HandheldPathConfig& config);
  KinematicSample At(double t_s) const;
  double duration_s() const { return duration_s_; }

 private:
  HandheldPathConfig config_;
  double spline_duration_s_ = 0.0;  // walking time along the spline at full rate [s]
  double ramp_s_ = 0.0;             // speed-up and slow-down time [s]
  double duration_s_ = 0.0;         // spline time plus one ramp [s]
  std::vector<CubicSpline> splines_;  // x, y, z, yaw
};

}  // namespace dve
