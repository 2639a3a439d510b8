// One case per validation message of the sensor model sections: sensors.camera (low-light
// camera), sensors.depth (D435 depth) and the IMU keys beyond the four noise densities (those
// are in scenario_yaml_test.cc).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/scenario_yaml.h"
#include "tests/test_utilities/scenario_errors.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

using testing::ScenarioLoadError;

struct ValidationCase {
  const char* yaml;
  const char* expected;
};

class SensorNoiseValidationTest : public ::testing::TestWithParam<ValidationCase> {};

TEST_P(SensorNoiseValidationTest, MessageNamesLineKeyAndValue) {
  EXPECT_THAT(ScenarioLoadError(GetParam().yaml), HasSubstr(GetParam().expected));
}

INSTANTIATE_TEST_SUITE_P(
    Camera, SensorNoiseValidationTest,
    ::testing::Values(
        ValidationCase{"sensors:\n  camera:\n    illuminance_scale: -0.1\n",
                       "bad.yaml:3: sensors.camera.illuminance_scale: must be in [0, 1e+06], got -0.1"},
        ValidationCase{"sensors:\n  camera:\n    exposure_s: 0\n",
                       "bad.yaml:3: sensors.camera.exposure_s: must be in [1e-06, 10], got 0"},
        ValidationCase{"sensors:\n  camera:\n    white_photon_rate_per_s: -5\n",
                       "bad.yaml:3: sensors.camera.white_photon_rate_per_s: must be >= 0, got -5"},
        ValidationCase{"sensors:\n  camera:\n    quantum_efficiency: 1.2\n",
                       "bad.yaml:3: sensors.camera.quantum_efficiency: must be in [0, 1], got 1.2"},
        ValidationCase{"sensors:\n  camera:\n    full_well_e: 0.5\n",
                       "bad.yaml:3: sensors.camera.full_well_e: must be in [1, 1e+07], got 0.5"},
        ValidationCase{"sensors:\n  camera:\n    read_noise_e: -1\n",
                       "bad.yaml:3: sensors.camera.read_noise_e: must be in [0, 10000], got -1"},
        ValidationCase{"sensors:\n  camera:\n    dark_current_e_per_s: .nan\n",
                       "bad.yaml:3: sensors.camera.dark_current_e_per_s: must be finite, got nan"},
        ValidationCase{"sensors:\n  camera:\n    conversion_gain_dn_per_e: 0\n",
                       "bad.yaml:3: sensors.camera.conversion_gain_dn_per_e: must be > 0, got 0"},
        ValidationCase{"sensors:\n  camera:\n    analog_gain: 0\n",
                       "bad.yaml:3: sensors.camera.analog_gain: must be in [0.001, 10000], got 0"},
        ValidationCase{"sensors:\n  camera:\n    adc_bits: 16\n",
                       "bad.yaml:3: sensors.camera.adc_bits: must be in [8, 12], got 16"},
        ValidationCase{"sensors:\n  camera:\n    black_level_dn: 4095\n",
                       "bad.yaml:3: sensors.camera.black_level_dn: must be in [0, 4094], got 4095"},
        ValidationCase{"sensors:\n  camera:\n    output_gamma: rec709\n",
                       "bad.yaml:3: sensors.camera.output_gamma: must be one of {srgb, linear}, "
                       "got 'rec709'"},
        ValidationCase{"sensors:\n  camera:\n    conversion_gain_dn_per_e: 1e-5\n    analog_gain: 1\n",
                       "bad.yaml:4: sensors.camera.analog_gain: gives a system gain of 1e-05 "
                       "DN/e-, below the supported 1e-4 DN/e-"}));

INSTANTIATE_TEST_SUITE_P(
    Depth, SensorNoiseValidationTest,
    ::testing::Values(
        ValidationCase{"sensors:\n  depth:\n    baseline_m: 0\n",
                       "bad.yaml:3: sensors.depth.baseline_m: must be in [0.001, 10], got 0"},
        ValidationCase{"sensors:\n  depth:\n    stereo_focal_px: 0\n",
                       "bad.yaml:3: sensors.depth.stereo_focal_px: must be in [1, 100000], got 0"},
        ValidationCase{"sensors:\n  depth:\n    subpixel_sigma_px: -0.08\n",
                       "bad.yaml:3: sensors.depth.subpixel_sigma_px: must be in [0, 10], got -0.08"},
        ValidationCase{"sensors:\n  depth:\n    disparity_step_px: 2\n",
                       "bad.yaml:3: sensors.depth.disparity_step_px: must be in [0, 1], got 2"},
        ValidationCase{"sensors:\n  depth:\n    depth_unit_m: 0\n",
                       "bad.yaml:3: sensors.depth.depth_unit_m: must be in [1e-06, 0.1], got 0"},
        ValidationCase{"sensors:\n  depth:\n    min_range_m: -1\n",
                       "bad.yaml:3: sensors.depth.min_range_m: must be >= 0, got -1"},
        ValidationCase{"sensors:\n  depth:\n    max_range_m: 0\n",
                       "bad.yaml:3: sensors.depth.max_range_m: must be > 0, got 0"},
        ValidationCase{"sensors:\n  depth:\n    min_range_m: 3\n    max_range_m: 2\n",
                       "bad.yaml:4: sensors.depth.max_range_m: must be above min_range_m (3), got 2"},
        ValidationCase{"sensors:\n  depth:\n    correlation_length_px: 80\n",
                       "bad.yaml:3: sensors.depth.correlation_length_px: must be in [0, 50], got 80"},
        ValidationCase{"sensors:\n  depth:\n    edge_jump_fraction: 0\n",
                       "bad.yaml:3: sensors.depth.edge_jump_fraction: must be > 0, got 0"},
        ValidationCase{"sensors:\n  depth:\n    edge_dropout_probability: 1.5\n",
                       "bad.yaml:3: sensors.depth.edge_dropout_probability: must be in [0, 1], got 1.5"},
        ValidationCase{"sensors:\n  depth:\n    flying_pixel_probability: -0.5\n",
                       "bad.yaml:3: sensors.depth.flying_pixel_probability: must be in [0, 1], got -0.5"},
        ValidationCase{"sensors:\n  depth:\n    edge_dropout_probability: 0.6\n"
                       "    flying_pixel_probability: 0.6\n",
                       "bad.yaml:4: sensors.depth.flying_pixel_probability: plus "
                       "edge_dropout_probability must be <= 1, got 1.2"},
        ValidationCase{"sensors:\n  depth:\n    grazing_hole_start_deg: 95\n",
                       "bad.yaml:3: sensors.depth.grazing_hole_start_deg: must be in [0, 90], got 95"}));

INSTANTIATE_TEST_SUITE_P(
    Imu, SensorNoiseValidationTest,
    ::testing::Values(
        ValidationCase{"sensors:\n  imu:\n    gyro_turn_on_bias_sigma: -1\n",
                       "bad.yaml:3: sensors.imu.gyro_turn_on_bias_sigma: must be >= 0, got -1"},
        ValidationCase{"sensors:\n  imu:\n    accel_turn_on_bias_sigma: -1\n",
                       "bad.yaml:3: sensors.imu.accel_turn_on_bias_sigma: must be >= 0, got -1"},
        ValidationCase{"sensors:\n  imu:\n    gyro_scale_factor_sigma: 0.5\n",
                       "bad.yaml:3: sensors.imu.gyro_scale_factor_sigma: must be in [0, 0.1], got 0.5"},
        ValidationCase{"sensors:\n  imu:\n    accel_scale_factor_sigma: 0.5\n",
                       "bad.yaml:3: sensors.imu.accel_scale_factor_sigma: must be in [0, 0.1], got 0.5"},
        ValidationCase{"sensors:\n  imu:\n    gyro_misalignment_sigma: 0.5\n",
                       "bad.yaml:3: sensors.imu.gyro_misalignment_sigma: must be in [0, 0.1], got 0.5"},
        ValidationCase{"sensors:\n  imu:\n    accel_misalignment_sigma: -0.5\n",
                       "bad.yaml:3: sensors.imu.accel_misalignment_sigma: must be in [0, 0.1], "
                       "got -0.5"}));

TEST(SensorNoiseConfigTest, PresetsLoadFromAnEmptySection) {
  const Scenario s = LoadScenarioYaml("sensors:\n  camera: {}\n  depth: {}\n", "presets.yaml");
  EXPECT_DOUBLE_EQ(s.sensors.camera.analog_gain, 8.0);
  EXPECT_DOUBLE_EQ(s.sensors.depth.baseline_m, 0.05);
  EXPECT_DOUBLE_EQ(s.sensors.depth.subpixel_sigma_px, 0.08);
}

}  // namespace
}  // namespace dve
