// The estimator's sensor constants come from the scenario's sensors: one spec, one formula.
#include "sim/scenario/assumed_sensors.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/scenario_yaml.h"

namespace dve {
namespace {

TEST(AssumedSensorsTest, ChangingTheD435BaselineMovesEverySigmaZ) {
  const Scenario nominal = LoadScenarioYaml("name: nominal\n", "nominal.yaml");
  const Scenario wide =
      LoadScenarioYaml("name: wide\nsensors:\n  depth:\n    baseline_m: 0.1\n", "wide.yaml");
  for (const double z : {0.5, 2.0, 6.0}) {
    const double truth = wide.sensors.depth.stereo().DepthSigma(z);
    // The front end's depth score and the filter's depth noise use the simulated D435's.
    EXPECT_DOUBLE_EQ(wide.estimator.features.depth.DepthError(z), truth) << "z = " << z;
    EXPECT_DOUBLE_EQ(wide.estimator.filter.depth.stereo().DepthSigma(z), truth) << "z = " << z;
    // Twice the baseline halves the noise, in all three.
    EXPECT_DOUBLE_EQ(2.0 * truth, nominal.sensors.depth.stereo().DepthSigma(z)) << "z = " << z;
    EXPECT_DOUBLE_EQ(2.0 * wide.estimator.features.depth.DepthError(z),
                     nominal.estimator.features.depth.DepthError(z));
    EXPECT_DOUBLE_EQ(2.0 * wide.estimator.filter.depth.stereo().DepthSigma(z),
                     nominal.estimator.filter.depth.stereo().DepthSigma(z));
  }
}

TEST(AssumedSensorsTest, EveryAssumedKeyFollowsItsSensorKey) {
  const Scenario s = LoadScenarioYaml(
      "name: other_sensors\n"
      "sensors:\n"
      "  imu: {gyro_noise_density: 1.0e-4, gyro_bias_random_walk: 2.0e-5,\n"
      "        accel_noise_density: 2.0e-3, accel_bias_random_walk: 1.0e-4,\n"
      "        gyro_bias_instability: 1.0e-4, accel_bias_instability: 1.0e-3}\n"
      "  depth: {stereo_focal_px: 424.2, baseline_m: 0.055, subpixel_sigma_px: 0.1}\n",
      "other.yaml");
  const FilterConfig& f = s.estimator.filter;
  EXPECT_EQ(f.imu_noise.gyro_noise_density, 1.0e-4);
  EXPECT_EQ(f.imu_noise.gyro_bias_random_walk, 2.0e-5);
  EXPECT_EQ(f.imu_noise.accel_noise_density, 2.0e-3);
  EXPECT_EQ(f.imu_noise.accel_bias_random_walk, 1.0e-4);
  EXPECT_EQ(f.depth.focal_px, 424.2);
  EXPECT_EQ(f.depth.baseline_m, 0.055);
  EXPECT_EQ(f.depth.subpixel_px, 0.1);
  const DepthScoreConfig& d = s.estimator.features.depth;
  EXPECT_EQ(d.stereo_focal_px, 424.2);
  EXPECT_EQ(d.stereo_baseline_m, 0.055);
  EXPECT_EQ(d.stereo_subpixel_px, 0.1);
  EXPECT_EQ(AssumedSensorKeys().size(), 15u);
}

TEST(AssumedSensorsTest, TheFilterStartsWithTheBiasUncertaintyTheImuSpecGives) {
  // The VN-100 by default: no turn-on bias, 10 deg/h and 0.04 mg in-run stability, and what a
  // 1 s static window leaves of the white noise.
  const Scenario vn100 = LoadScenarioYaml("name: vn100\n", "vn100.yaml");
  const FilterInitConfig& init = vn100.estimator.filter.init;
  EXPECT_NEAR(init.gyro_bias_sigma, std::hypot(4.8481368e-5, 6.11e-5), 1e-12);
  EXPECT_NEAR(init.accel_bias_sigma, std::hypot(3.92266e-4, 1.37e-3), 1e-12);
  // The tilt that levelling by the mean specific force leaves: that bias over g.
  EXPECT_NEAR(init.roll_pitch_sigma, std::hypot(3.92266e-4, 1.37e-3) / 9.81, 1e-12);
  // A turn-on bias and a longer static window.
  const Scenario turn_on = LoadScenarioYaml(
      "name: turn_on\n"
      "sensors:\n  imu: {gyro_turn_on_bias_sigma: 0.01, accel_turn_on_bias_sigma: 0.05,\n"
      "                  gyro_bias_instability: 0, accel_bias_instability: 0}\n"
      "estimator:\n  filter:\n    init: {static_duration_s: 4.0}\n",
      "turn_on.yaml");
  EXPECT_NEAR(turn_on.estimator.filter.init.gyro_bias_sigma,
              std::hypot(0.01, 6.11e-5 / 2.0), 1e-12);
  EXPECT_NEAR(turn_on.estimator.filter.init.accel_bias_sigma,
              std::hypot(0.05, 1.37e-3 / 2.0), 1e-12);
  EXPECT_NEAR(turn_on.estimator.filter.init.roll_pitch_sigma,
              std::hypot(0.05, 1.37e-3 / 2.0) / 9.81, 1e-12);
}

TEST(AssumedSensorsTest, TheFilterAssumesTheCamerasShutter) {
  // The D435's colour camera by default: rows read out 50 us apart over a 30 ms exposure.
  const Scenario rolling = LoadScenarioYaml("name: rolling\n", "rolling.yaml");
  EXPECT_EQ(rolling.estimator.filter.shutter.row_readout_s, 5.0e-5);
  EXPECT_EQ(rolling.estimator.filter.shutter.exposure_s, 0.03);
  const Scenario other = LoadScenarioYaml(
      "name: other\nsensors:\n  camera: {exposure_s: 0.02}\n"
      "  camera_timing: {row_readout_s: 2.0e-5}\n",
      "other.yaml");
  EXPECT_EQ(other.estimator.filter.shutter.row_readout_s, 2.0e-5);
  EXPECT_EQ(other.estimator.filter.shutter.exposure_s, 0.02);
  // Without motion blur the exposure leaves no smear to assume.
  const Scenario unblurred = LoadScenarioYaml(
      "name: unblurred\nsensors:\n  camera_timing: {motion_blur: false, row_readout_s: 0}\n",
      "unblurred.yaml");
  EXPECT_EQ(unblurred.estimator.filter.shutter.row_readout_s, 0.0);
  EXPECT_EQ(unblurred.estimator.filter.shutter.exposure_s, 0.0);
}

TEST(AssumedSensorsTest, AnExplicitEstimatorKeyIsAMisSpecification) {
  // The estimator believes a quieter D435 than the one it gets; everything else follows.
  const Scenario s = LoadScenarioYaml(
      "name: quieter\n"
      "sensors:\n  depth: {subpixel_sigma_px: 0.12}\n"
      "estimator:\n  filter:\n    depth: {subpixel_px: 0.04}\n",
      "quieter.yaml");
  EXPECT_EQ(s.sensors.depth.subpixel_sigma_px, 0.12);
  EXPECT_EQ(s.estimator.filter.depth.subpixel_px, 0.04);
  EXPECT_EQ(s.estimator.features.depth.stereo_subpixel_px, 0.12);
  // The resolved scenario holds both and loads back to the same values.
  const Scenario again = LoadScenarioYaml(ScenarioToYaml(s), "resolved.yaml");
  EXPECT_EQ(again.sensors.depth.subpixel_sigma_px, 0.12);
  EXPECT_EQ(again.estimator.filter.depth.subpixel_px, 0.04);
  EXPECT_EQ(again.estimator.features.depth.stereo_subpixel_px, 0.12);
  EXPECT_EQ(ScenarioToYaml(again), ScenarioToYaml(s));
}

}  // namespace
}  // namespace dve
