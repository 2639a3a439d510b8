#include "sim/scenario/reference_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/scenario_yaml.h"
#include "tests/test_utilities/scenario_errors.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

std::string LoadError(const std::string& text) {
  return testing::ScenarioLoadError(text, "reference.yaml");
}

struct BadValue {
  std::string yaml;     // the reference section
  std::string message;  // what the error must say
};

class ReferenceConfigTest : public ::testing::TestWithParam<BadValue> {};

TEST_P(ReferenceConfigTest, NamesTheKeyAndTheProblem) {
  EXPECT_THAT(LoadError("reference:\n" + GetParam().yaml), HasSubstr(GetParam().message));
}

constexpr const char* kTwoWaypoints =
    "    waypoints: [{position: [0, 0, 1]}, {position: [1, 0, 1]}]\n";

INSTANTIATE_TEST_SUITE_P(
    EveryCheck, ReferenceConfigTest,
    ::testing::Values(
        BadValue{"  kind: circle\n",
                 "reference.kind: must be one of {hover, rectangle, waypoints, handheld}, got "
                 "'circle'"},
        BadValue{"  hover_position: [0, .nan, 1]\n", "reference.hover_position[1]: must be finite"},
        BadValue{"  hover_yaw_deg: .inf\n", "reference.hover_yaw_deg: must be finite"},
        BadValue{"  takeoff_speed_m_s: 0\n", "reference.takeoff_speed_m_s: must be in [0.01, 10]"},
        BadValue{"  settle_s: -1\n", "reference.settle_s: must be >= 0"},
        BadValue{"  rectangle: {start: [.nan, 0, 1]}\n",
                 "reference.rectangle.start[0]: must be finite"},
        BadValue{"  rectangle: {length_m: 0}\n", "reference.rectangle.length_m: must be > 0"},
        BadValue{"  rectangle: {width_m: -1}\n", "reference.rectangle.width_m: must be > 0"},
        BadValue{"  rectangle: {corner: sharp}\n",
                 "reference.rectangle.corner: must be one of {stop, round}, got 'sharp'"},
        BadValue{"  rectangle: {corner_radius_m: 0}\n",
                 "reference.rectangle.corner_radius_m: must be > 0"},
        BadValue{"  rectangle: {corner: round, corner_radius_m: 1.0}\n",
                 "reference.rectangle.corner_radius_m: twice the radius must be shorter than the "
                 "shorter side 1.95 m, got 1"},
        BadValue{"  rectangle: {speed_m_s: 20}\n",
                 "reference.rectangle.speed_m_s: must be in [0.01, 10]"},
        BadValue{"  rectangle: {laps: 0}\n",
                 "reference.rectangle.laps: must be in [1, 1000], got 0"},
        BadValue{"  rectangle: {yaw_deg: .nan}\n", "reference.rectangle.yaw_deg: must be finite"},
        BadValue{"  waypoints: {points: [[0, 0, .inf]]}\n",
                 "reference.waypoints.points[0][2]: must be finite"},
        BadValue{"  waypoints: {speed_m_s: 0}\n",
                 "reference.waypoints.speed_m_s: must be in [0.01, 10]"},
        BadValue{"  waypoints: {hold_s: -1}\n", "reference.waypoints.hold_s: must be >= 0"},
        BadValue{"  waypoints: {yaw_deg: .nan}\n", "reference.waypoints.yaw_deg: must be finite"},
        BadValue{"  kind: waypoints\n",
                 "reference.waypoints.points: kind 'waypoints' needs at least one point"},
        BadValue{"  kind: handheld\n  handheld:\n    waypoints: [{position: [0, 0, 1]}]\n",
                 "reference.handheld.waypoints: kind 'handheld' needs at least two waypoints, "
                 "got 1"},
        BadValue{"  handheld:\n    waypoints: [{position: [0, 0, .nan]}]\n",
                 "reference.handheld.waypoints[0].position[2]: must be finite"},
        BadValue{"  handheld:\n    waypoints: [{position: [0, 0, 1], yaw_deg: .inf}]\n",
                 "reference.handheld.waypoints[0].yaw_deg: must be finite"},
        BadValue{"  handheld:\n    waypoints: [{position: [0, 0, 1]}, {position: [0, 0, 1]}]\n",
                 "reference.handheld.waypoints[1].position: must be at least 1 mm from the "
                 "waypoint before it"},
        BadValue{std::string("  handheld:\n") + kTwoWaypoints + "    walking_speed_m_s: 0\n",
                 "reference.handheld.walking_speed_m_s: must be in [0.05, 5]"},
        BadValue{"  handheld: {step_frequency_hz: 9}\n",
                 "reference.handheld.step_frequency_hz: must be in [0.1, 5]"},
        BadValue{"  handheld: {bob_amplitude_m: 1}\n",
                 "reference.handheld.bob_amplitude_m: must be in [0, 0.2]"},
        BadValue{"  handheld: {sway_amplitude_m: -1}\n",
                 "reference.handheld.sway_amplitude_m: must be in [0, 0.2]"},
        BadValue{"  handheld: {roll_amplitude_deg: 45}\n",
                 "reference.handheld.roll_amplitude_deg: must be in [0, 30]"},
        BadValue{"  handheld: {pitch_amplitude_deg: 45}\n",
                 "reference.handheld.pitch_amplitude_deg: must be in [0, 30]"},
        BadValue{"  handheld: {yaw_amplitude_deg: 45}\n",
                 "reference.handheld.yaw_amplitude_deg: must be in [0, 30]"},
        BadValue{"  handheld: {ramp_s: 0}\n", "reference.handheld.ramp_s: must be > 0"}));

TEST(ReferenceConfigTest, PassCriteriaRejectNegativeBounds) {
  EXPECT_THAT(LoadError("pass_criteria: {tracking_rms_max_m: -1}\n"),
              HasSubstr("pass_criteria.tracking_rms_max_m: must be >= 0"));
  EXPECT_THAT(LoadError("pass_criteria: {tracking_error_max_m: -1}\n"),
              HasSubstr("pass_criteria.tracking_error_max_m: must be >= 0"));
  EXPECT_THAT(LoadError("pass_criteria: {ate_rmse_max_m: -1}\n"),
              HasSubstr("pass_criteria.ate_rmse_max_m: must be >= 0"));
  EXPECT_THAT(LoadError("pass_criteria: {final_drift_max_percent: -1}\n"),
              HasSubstr("pass_criteria.final_drift_max_percent: must be >= 0"));
}

TEST(ReferenceConfigTest, ShippedScenariosLoad) {
  for (const char* file : {"scenarios/rectangle_flight_truth.yaml",
                           "scenarios/dark_room_handheld_path.yaml",
                           "scenarios/rectangle_flight_lowlight.yaml",
                           "scenarios/rectangle_flight_dark.yaml",
                           "scenarios/dark_room_handheld.yaml"}) {
    EXPECT_NO_THROW(LoadScenarioFile(file)) << file;
  }
}

}  // namespace
}  // namespace dve
