#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "estimator/core/config.h"

namespace dve {

/// The paper's rectangle: corners start, start + length x, + width y, + width y only, flown
/// counter-clockwise seen from above at constant altitude (start's z).
struct RectangleConfig {
  Eigen::Vector3d start = Eigen::Vector3d(0.0, 0.0, 1.0);  ///< first corner p_W [m]
  double length_m = 4.8;     ///< side along +x_W [m] (paper: 4.8 m)
  double width_m = 1.95;     ///< side along +y_W [m] (paper: 1.95 m)
  /// "stop": each side is a rest-to-rest minimum-jerk move (peak speed speed_m_s);
  /// "round": constant speed_m_s along sides joined by quarter circles of corner_radius_m.
  std::string corner = "stop";
  double corner_radius_m = 0.4;  ///< radius of rounded corners [m]
  double speed_m_s = 0.5;        ///< peak (stop) or cruise (round) speed [m/s]
  int laps = 2;                  ///< times around
  double yaw_deg = 0.0;          ///< heading held throughout [deg]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("start", start);
    a.Field("length_m", length_m);
    a.Field("width_m", width_m);
    a.Field("corner", corner);
    a.Field("corner_radius_m", corner_radius_m);
    a.Field("speed_m_s", speed_m_s);
    a.Field("laps", laps);
    a.Field("yaw_deg", yaw_deg);
  }
  void Validate() const;
};

/// Points visited in order, each reached at rest by a minimum-jerk move, held hold_s.
struct WaypointListConfig {
  std::vector<Eigen::Vector3d> points;  ///< p_W [m]
  double speed_m_s = 0.5;               ///< peak speed of each move [m/s]
  double hold_s = 1.0;                  ///< rest at each point [s]
  double yaw_deg = 0.0;                 ///< heading held throughout [deg]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("points", points);
    a.Field("speed_m_s", speed_m_s);
    a.Field("hold_s", hold_s);
    a.Field("yaw_deg", yaw_deg);
  }
  void Validate() const;
};

/// One point of a hand-held path: where the sensor unit passes and where it looks.
struct HandheldWaypointConfig {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< p_WB [m]
  double yaw_deg = 0.0;                                ///< heading of B at this point [deg]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("position", position);
    a.Field("yaw_deg", yaw_deg);
  }
  void Validate() const;
};

/// A sensor unit carried by a walking person: a C2 cubic spline through the waypoints, timed by
/// walking speed and at rest at both ends, plus the gait: vertical bobbing at the step
/// frequency, lateral sway at half of it, and small roll/pitch/yaw wobbles. The gait fades in
/// and out over ramp_s so the path starts and ends at rest.
struct HandheldPathConfig {
  std::vector<HandheldWaypointConfig> waypoints;
  double walking_speed_m_s = 0.8;    ///< mean speed between waypoints [m/s]
  double step_frequency_hz = 1.8;    ///< steps per second (bobbing frequency) [Hz]
  double bob_amplitude_m = 0.015;    ///< vertical bobbing amplitude [m]
  double sway_amplitude_m = 0.01;    ///< lateral sway amplitude [m]
  double roll_amplitude_deg = 2.0;   ///< roll wobble amplitude [deg]
  double pitch_amplitude_deg = 2.0;  ///< pitch wobble amplitude [deg]
  double yaw_amplitude_deg = 3.0;    ///< yaw wobble amplitude [deg]
  double ramp_s = 1.0;               ///< fade-in and fade-out of the gait [s]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("waypoints", waypoints);
    a.Field("walking_speed_m_s", walking_speed_m_s);
    a.Field("step_frequency_hz", step_frequency_hz);
    a.Field("bob_amplitude_m", bob_amplitude_m);
    a.Field("sway_amplitude_m", sway_amplitude_m);
    a.Field("roll_amplitude_deg", roll_amplitude_deg);
    a.Field("pitch_amplitude_deg", pitch_amplitude_deg);
    a.Field("yaw_amplitude_deg", yaw_amplitude_deg);
    a.Field("ramp_s", ramp_s);
  }
  void Validate() const;
};

/// What the vehicle (or the hand) follows. Flown kinds (hover, rectangle, waypoints) begin with
/// a take-off: a minimum-jerk climb from the start position straight up to the altitude of the
/// pattern's first point, a level minimum-jerk move to that point, then settle_s at rest there;
/// after the pattern the last point is held. "handheld" moves the sensor unit kinematically
/// along handheld, with no controller.
struct ReferenceConfig {
  std::string kind = "hover";  ///< hover | rectangle | waypoints | handheld
  Eigen::Vector3d hover_position = Eigen::Vector3d(0.0, 0.0, 1.0);  ///< p_W for hover [m]
  double hover_yaw_deg = 0.0;        ///< heading for hover [deg]
  double takeoff_speed_m_s = 0.5;    ///< peak speed of the take-off move [m/s]
  double settle_s = 2.0;             ///< rest at the first point before the pattern [s]
  RectangleConfig rectangle;
  WaypointListConfig waypoints;
  HandheldPathConfig handheld;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("kind", kind);
    a.Field("hover_position", hover_position);
    a.Field("hover_yaw_deg", hover_yaw_deg);
    a.Field("takeoff_speed_m_s", takeoff_speed_m_s);
    a.Field("settle_s", settle_s);
    a.Field("rectangle", rectangle);
    a.Field("waypoints", waypoints);
    a.Field("handheld", handheld);
  }
  void Validate() const;
};

}  // namespace dve
