#include "sim/scenario/reference_config.h"

#include <algorithm>

namespace dve {
namespace {

void RequireFiniteVector(const std::string& key, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) RequireFinite(key + "[" + std::to_string(i) + "]", v[i]);
}

}  // namespace

void RectangleConfig::Validate() const {
  RequireFiniteVector("start", start);
  RequirePositive("length_m", length_m);
  RequirePositive("width_m", width_m);
  RequireOneOf("corner", corner, {"stop", "round"});
  RequirePositive("corner_radius_m", corner_radius_m);
  if (corner == "round" && !(2.0 * corner_radius_m < std::min(length_m, width_m))) {
    throw ConfigError("corner_radius_m", "twice the radius must be shorter than the shorter side " +
                                             FormatValue(std::min(length_m, width_m)) +
                                             " m, got " + FormatValue(corner_radius_m));
  }
  RequireInRange("speed_m_s", speed_m_s, 0.01, 10.0);
  RequireInRange("laps", laps, 1, 1000);
  RequireFinite("yaw_deg", yaw_deg);
}

void WaypointListConfig::Validate() const {
  for (std::size_t i = 0; i < points.size(); ++i) {
    RequireFiniteVector("points[" + std::to_string(i) + "]", points[i]);
  }
  RequireInRange("speed_m_s", speed_m_s, 0.01, 10.0);
  RequireAtLeast("hold_s", hold_s, 0.0);
  RequireFinite("yaw_deg", yaw_deg);
}

void HandheldWaypointConfig::Validate() const {
  RequireFiniteVector("position", position);
  RequireFinite("yaw_deg", yaw_deg);
}

void HandheldPathConfig::Validate() const {
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    ValidateNested("waypoints[" + std::to_string(i) + "]", waypoints[i]);
  }
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if ((waypoints[i].position - waypoints[i - 1].position).norm() < 1e-3) {
      throw ConfigError("waypoints[" + std::to_string(i) + "].position",
                        "must be at least 1 mm from the waypoint before it");
    }
  }
  RequireInRange("walking_speed_m_s", walking_speed_m_s, 0.05, 5.0);
  RequireInRange("step_frequency_hz", step_frequency_hz, 0.1, 5.0);
  RequireInRange("bob_amplitude_m", bob_amplitude_m, 0.0, 0.2);
  RequireInRange("sway_amplitude_m", sway_amplitude_m, 0.0, 0.2);
  RequireInRange("roll_amplitude_deg", roll_amplitude_deg, 0.0, 30.0);
  RequireInRange("pitch_amplitude_deg", pitch_amplitude_deg, 0.0, 30.0);
  RequireInRange("yaw_amplitude_deg", yaw_amplitude_deg, 0.0, 30.0);
  RequirePositive("ramp_s", ramp_s);
}

void ReferenceConfig::Validate() const {
  RequireOneOf("kind", kind, {"hover", "rectangle", "waypoints", "handheld"});
  RequireFiniteVector("hover_position", hover_position);
  RequireFinite("hover_yaw_deg", hover_yaw_deg);
  RequireInRange("takeoff_speed_m_s", takeoff_speed_m_s, 0.01, 10.0);
  RequireAtLeast("settle_s", settle_s, 0.0);
  ValidateNested("rectangle", rectangle);
  ValidateNested("waypoints", waypoints);
  ValidateNested("handheld", handheld);
  if (kind == "waypoints" && waypoints.points.empty()) {
    throw ConfigError("waypoints.points", "kind 'waypoints' needs at least one point");
  }
  if (kind == "handheld" && handheld.waypoints.size() < 2) {
    throw ConfigError("handheld.waypoints", "kind 'handheld' needs at least two waypoints, got " +
                                                std::to_string(handheld.waypoints.size()));
  }
}

}  // namespace dve
