#include "sim/scenario/assumed_sensors.h"

#include <vector>

namespace dve {
namespace {

/// A key pair: the estimator field it fills and the sensor value it takes.
struct Binding {
  AssumedSensorKey keys;
  double* estimator;
  double sensor;
};

std::vector<Binding> Bindings(Scenario& s) {
  const DepthNoiseConfig& d = s.sensors.depth;
  const ImuConfig& imu = s.sensors.imu;
  DepthScoreConfig& score = s.estimator.features.depth;
  FilterDepthConfig& filter_depth = s.estimator.filter.depth;
  FilterImuNoiseConfig& filter_imu = s.estimator.filter.imu_noise;
  FilterShutterConfig& shutter = s.estimator.filter.shutter;
  const CameraTimingConfig& timing = s.sensors.camera_timing;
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
