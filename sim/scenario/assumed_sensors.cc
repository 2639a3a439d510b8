#include "sim/scenario/assumed_sensors.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dve {
namespace {

/// A key pair: the estimator field it fills and the sensor value it takes.
struct Binding {
  AssumedSensorKey keys;
  double* estimator;
  double sensor;
};

/// How far an IMU bias may be from zero when the estimator starts from the true state, which
/// gives it no bias: the turn-on bias and the in-run bias stability, and what a static window
/// of `static_duration_s` leaves of the white noise `noise_density`, in quadrature. At least
/// 1e-9 (a noise-free IMU), so that the sigma stays positive.
double StartingBiasSigma(double turn_on_sigma, double instability, double noise_density,
                         double static_duration_s) {
  double var = turn_on_sigma * turn_on_sigma + instability * instability;
  if (static_duration_s > 0.0) var += noise_density * noise_density / static_duration_s;
  return std::max(std::sqrt(var), 1e-9);
}

std::vector<Binding> Bindings(Scenario& s) {
  const DepthNoiseConfig& d = s.sensors.depth;
  const ImuConfig& imu = s.sensors.imu;
  DepthScoreConfig& score = s.estimator.features.depth;
  FilterDepthConfig& filter_depth = s.estimator.filter.depth;
  FilterImuNoiseConfig& filter_imu = s.estimator.filter.imu_noise;
  FilterShutterConfig& shutter = s.estimator.filter.shutter;
  const CameraTimingConfig& timing = s.sensors.camera_timing;
  FilterInitConfig& init = s.estimator.filter.init;
  const double accel_start_sigma =
      StartingBiasSigma(imu.accel_turn_on_bias_sigma, imu.accel_bias_instability,
                        imu.accel_noise_density, init.static_duration_s);
  return {
      {{"estimator.features.depth.stereo_focal_px", "sensors.depth.stereo_focal_px"},
       &score.stereo_focal_px, d.stereo_focal_px},
      {{"estimator.features.depth.stereo_baseline_m", "sensors.depth.baseline_m"},
       &score.stereo_baseline_m, d.baseline_m},
      {{"estimator.features.depth.stereo_subpixel_px", "sensors.depth.subpixel_sigma_px"},
       &score.stereo_subpixel_px, d.subpixel_sigma_px},
      {{"estimator.filter.depth.focal_px", "sensors.depth.stereo_focal_px"},
       &filter_depth.focal_px, d.stereo_focal_px},
      {{"estimator.filter.depth.baseline_m", "sensors.depth.baseline_m"},
       &filter_depth.baseline_m, d.baseline_m},
      {{"estimator.filter.depth.subpixel_px", "sensors.depth.subpixel_sigma_px"},
       &filter_depth.subpixel_px, d.subpixel_sigma_px},
      {{"estimator.filter.imu_noise.gyro_noise_density", "sensors.imu.gyro_noise_density"},
       &filter_imu.gyro_noise_density, imu.gyro_noise_density},
      {{"estimator.filter.imu_noise.gyro_bias_random_walk", "sensors.imu.gyro_bias_random_walk"},
       &filter_imu.gyro_bias_random_walk, imu.gyro_bias_random_walk},
      {{"estimator.filter.imu_noise.accel_noise_density", "sensors.imu.accel_noise_density"},
       &filter_imu.accel_noise_density, imu.accel_noise_density},
      {{"estimator.filter.imu_noise.accel_bias_random_walk", "sensors.imu.accel_bias_random_walk"},
       &filter_imu.accel_bias_random_walk, imu.accel_bias_random_walk},
      {{"estimator.filter.init.gyro_bias_sigma",
        "sensors.imu.gyro_turn_on_bias_sigma, gyro_bias_instability, gyro_noise_density"},
       &init.gyro_bias_sigma,
       StartingBiasSigma(imu.gyro_turn_on_bias_sigma, imu.gyro_bias_instability,
                         imu.gyro_noise_density, init.static_duration_s)},
      {{"estimator.filter.init.accel_bias_sigma",
        "sensors.imu.accel_turn_on_bias_sigma, accel_bias_instability, accel_noise_density"},
       &init.accel_bias_sigma, accel_start_sigma},
      // A static window levels the IMU by its mean specific force, whose horizontal error is
      // the accelerometer's bias and averaged noise: that over g is the tilt it leaves [rad].
      {{"estimator.filter.init.roll_pitch_sigma",
        "sensors.imu.accel_turn_on_bias_sigma, accel_bias_instability, accel_noise_density"},
       &init.roll_pitch_sigma, accel_start_sigma / s.estimator.filter.gravity},
      {{"estimator.filter.shutter.row_readout_s", "sensors.camera_timing.row_readout_s"},
       &shutter.row_readout_s, timing.row_readout_s},
      // The smear exists only with motion_blur; without it the exposure leaves no trace.
      {{"estimator.filter.shutter.exposure_s", "sensors.camera.exposure_s"},
       &shutter.exposure_s, timing.SmearS(s.sensors.camera.exposure_s)},
  };
}

}  // namespace

const std::vector<AssumedSensorKey>& AssumedSensorKeys() {
  static const std::vector<AssumedSensorKey> keys = [] {
    Scenario scratch;
    std::vector<AssumedSensorKey> all;
    for (const Binding& b : Bindings(scratch)) all.push_back(b.keys);
    return all;
  }();
  return keys;
}

void FillAssumedSensorModel(Scenario& scenario,
                            const std::function<bool(const std::string&)>& given) {
  for (const Binding& b : Bindings(scenario)) {
    if (!given(b.keys.estimator_key)) *b.estimator = b.sensor;
  }
}

}  // namespace dve
