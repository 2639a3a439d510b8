#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sim/scenario/reference_config.h"

namespace dve {

/// Where the vehicle should be at one time. All of B (body origin) in W.
struct FlightReferencePoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< position p_WB [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< velocity v_WB_W [m/s]
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  ///< acceleration a_WB_W [m/s^2]
  double yaw = 0.0;       ///< heading, Z-Y-X Euler yaw of R_WB [rad]
  double yaw_rate = 0.0;  ///< its time derivative [rad/s]
};

/// One timed piece of a flight reference; `tau` is the time since the piece began [s].
class ReferenceSegment {
 public:
  virtual ~ReferenceSegment() = default;
  virtual double duration_s() const = 0;
  virtual FlightReferencePoint At(double tau) const = 0;
};

/// Rest-to-rest minimum-jerk move from `from` to `to`, peak speed `peak_speed` (a zero-length
/// move is a hold of zero duration).
std::unique_ptr<ReferenceSegment> MakeMinimumJerkMove(const Eigen::Vector3d& from,
                                                      const Eigen::Vector3d& to, double peak_speed,
                                                      double yaw);
/// Rest at `where` for `duration` seconds.
std::unique_ptr<ReferenceSegment> MakeHold(const Eigen::Vector3d& where, double duration,
                                           double yaw);
/// `laps` times around the rectangle with corners rounded to `radius`, at constant `speed`
/// between a minimum-jerk speed-up from rest and slow-down to rest at the loop's start point.
std::unique_ptr<ReferenceSegment> MakeRoundedRectangle(const RectangleConfig& rectangle);
/// First point of the rounded rectangle loop (the start of its first straight side).
Eigen::Vector3d RoundedRectangleStart(const RectangleConfig& rectangle);

/// A flight reference: segments one after another, the last point held after the end.
class FlightReference {
 public:
  void Append(std::unique_ptr<ReferenceSegment> segment);
  FlightReferencePoint At(double t_s) const;
  /// When the last segment ends [s]; afterwards the reference rests at its last point.
  double end_time_s() const { return end_time_s_; }

 private:
  std::vector<std::unique_ptr<ReferenceSegment>> segments_;
  std::vector<double> start_times_s_;
  double end_time_s_ = 0.0;
};

/// The flown reference a scenario asks for (kind hover, rectangle or waypoints): take-off from
/// the start position p_WB [m] to the first point, settle there, fly the pattern, hold the last
/// point. Throws ConfigError for kind "handheld" (that is HandheldPath's).
FlightReference MakeFlightReference(const ReferenceConfig& reference,
                                    const Eigen::Vector3d& start_p_WB);

}  // namespace dve
