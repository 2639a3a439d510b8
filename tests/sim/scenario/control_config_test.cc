#include "sim/scenario/control_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/scenario_yaml.h"
#include "tests/test_utilities/scenario_errors.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

std::string LoadError(const std::string& text) {
  return testing::ScenarioLoadError(text, "control.yaml");
}

struct BadValue {
  std::string yaml;      // the control section
  std::string message;   // what the error must say
};

class ControlConfigTest : public ::testing::TestWithParam<BadValue> {};

TEST_P(ControlConfigTest, NamesTheKeyAndTheProblem) {
  EXPECT_THAT(LoadError("control:\n" + GetParam().yaml), HasSubstr(GetParam().message));
}

INSTANTIATE_TEST_SUITE_P(
    EveryCheck, ControlConfigTest,
    ::testing::Values(
        BadValue{"  feedback: estimator\n",
                 "control.feedback: must be one of {truth, estimate}, got 'estimator'"},
        BadValue{"  mpc: {mass_kg: 0}\n", "control.mpc.mass_kg: must be > 0, got 0"},
        BadValue{"  mpc: {roll_time_constant_s: -1}\n",
                 "control.mpc.roll_time_constant_s: must be > 0"},
        BadValue{"  mpc: {pitch_time_constant_s: 0}\n",
                 "control.mpc.pitch_time_constant_s: must be > 0"},
        BadValue{"  mpc: {roll_gain: 0}\n", "control.mpc.roll_gain: must be > 0"},
        BadValue{"  mpc: {pitch_gain: 0}\n", "control.mpc.pitch_gain: must be > 0"},
        BadValue{"  mpc: {drag_coefficients: [0, -1, 0]}\n",
                 "control.mpc.drag_coefficients[1]: must be >= 0"},
        BadValue{"  mpc: {q_position: [1, 1, -1]}\n", "control.mpc.q_position[2]: must be >= 0"},
        BadValue{"  mpc: {q_velocity: [-1, 1, 1]}\n", "control.mpc.q_velocity[0]: must be >= 0"},
        BadValue{"  mpc: {q_roll: -1}\n", "control.mpc.q_roll: must be >= 0"},
        BadValue{"  mpc: {q_pitch: -1}\n", "control.mpc.q_pitch: must be >= 0"},
        BadValue{"  mpc: {r_input: [1, 0, 1]}\n", "control.mpc.r_input[1]: must be > 0"},
        BadValue{"  mpc: {r_delta: [1, 1, -1]}\n", "control.mpc.r_delta[2]: must be >= 0"},
        BadValue{"  mpc: {roll_max_deg: 80}\n",
                 "control.mpc.roll_max_deg: must be in [1, 60], got 80"},
        BadValue{"  mpc: {pitch_max_deg: 0.5}\n", "control.mpc.pitch_max_deg: must be in [1, 60]"},
        BadValue{"  mpc: {thrust_min_m_s2: -1}\n", "control.mpc.thrust_min_m_s2: must be >= 0"},
        BadValue{"  mpc: {thrust_min_m_s2: 10}\n",
                 "control.mpc.thrust_min_m_s2: must be below gravity 9.81"},
        BadValue{"  mpc: {thrust_max_m_s2: 9}\n",
                 "control.mpc.thrust_max_m_s2: must exceed gravity 9.81"},
        BadValue{"  mpc: {yaw_rate_max_deg_s: 0}\n", "control.mpc.yaw_rate_max_deg_s: must be > 0"},
        BadValue{"  mpc: {yaw_gain: -1}\n", "control.mpc.yaw_gain: must be >= 0"},
        BadValue{"  mpc: {horizon_steps: 0}\n", "control.mpc.horizon_steps: must be in [1, 100]"},
        BadValue{"  mpc: {prediction_step_s: 2}\n",
                 "control.mpc.prediction_step_s: must be in [0.001, 1]"},
        BadValue{"  mpc: {riccati_iterations: 0}\n",
                 "control.mpc.riccati_iterations: must be in [1, 100000]"},
        BadValue{"  mpc: {integrator_gain_xy: -1}\n",
                 "control.mpc.integrator_gain_xy: must be >= 0"},
        BadValue{"  mpc: {integrator_gain_z: -1}\n", "control.mpc.integrator_gain_z: must be >= 0"},
        BadValue{"  mpc: {integrator_limit_m_s: -1}\n",
                 "control.mpc.integrator_limit_m_s: must be >= 0"},
        BadValue{"  mpc: {antiwindup_ball_m: 0}\n", "control.mpc.antiwindup_ball_m: must be > 0"},
        BadValue{"  mpc: {observer: {velocity_process_sigma: 0}}\n",
                 "control.mpc.observer.velocity_process_sigma: must be > 0"},
        BadValue{"  mpc: {observer: {disturbance_process_sigma: 0}}\n",
                 "control.mpc.observer.disturbance_process_sigma: must be > 0"},
        BadValue{"  mpc: {observer: {velocity_measurement_sigma: 0}}\n",
                 "control.mpc.observer.velocity_measurement_sigma: must be > 0"},
        BadValue{"  mpc: {observer: {disturbance_limit: [1, -1, 1]}}\n",
                 "control.mpc.observer.disturbance_limit[1]: must be >= 0"},
        BadValue{"  attitude: {angle_gain: 0}\n", "control.attitude.angle_gain: must be > 0"},
        BadValue{"  attitude: {rate_gain: 0}\n", "control.attitude.rate_gain: must be > 0"},
        BadValue{"  attitude: {rate_integral_gain: -1}\n",
                 "control.attitude.rate_integral_gain: must be >= 0"},
        BadValue{"  attitude: {rate_integral_limit: -1}\n",
                 "control.attitude.rate_integral_limit: must be >= 0"},
        BadValue{"  mpc: {horizon_step: 20}\n",
                 "control.mpc.horizon_step: unknown key (did you mean 'horizon_steps'?)"}));

TEST(ControlConfigTest, ErrorsNameTheLine) {
  EXPECT_THAT(LoadError("name: x\ncontrol:\n  mpc:\n    mass_kg: -2\n"),
              HasSubstr("control.yaml:4: control.mpc.mass_kg"));
}

TEST(ControlConfigTest, DefaultsValidate) { EXPECT_NO_THROW(ControlConfig{}.Validate()); }

}  // namespace
}  // namespace dve
