#pragma once

#include "estimator/core/config.h"

namespace dve {

/// Noise of a strapdown IMU in the Kalibr continuous-time model (per axis, frame I).
/// Defaults: VectorNav VN-100 figures as quoted in public configurations (datasheet:
/// 0.0035 deg/s/sqrt(Hz) and 0.14 mg/sqrt(Hz)), the in-run bias stability (10 deg/h, 0.04 mg)
/// as flicker noise (sim/sensors/bias_instability.h); the gyro bias random walk is an
/// assumption.
/// The sample rate is rates.imu_hz (the paper's 200 Hz); the mounting (lever arm and
/// orientation) is the vehicle model's "imu" site, not configured here.
struct ImuConfig {
  double gyro_noise_density = 6.11e-5;       ///< sigma_g [rad/s/sqrt(Hz)]
  double gyro_bias_random_walk = 4.0e-6;     ///< sigma_bg [rad/s^2/sqrt(Hz)]
  double accel_noise_density = 1.37e-3;      ///< sigma_a [m/s^2/sqrt(Hz)]
  double accel_bias_random_walk = 5.0e-5;    ///< sigma_ba [m/s^3/sqrt(Hz)]
  /// In-run bias stability: the minimum of the axis's Allan deviation, white noise and random
  /// walk included (what datasheets quote); 0 for none. Must exceed the minimum the white
  /// noise and random walk give alone, sqrt(2 N K / sqrt(3)).
  double gyro_bias_instability = 4.8481368e-5;  ///< [rad/s] (10 deg/h)
  double accel_bias_instability = 3.9226600e-4; ///< [m/s^2] (0.04 mg, g = 9.80665 m/s^2)

  /// Turn-on errors, drawn once per run from zero-mean normals with these standard deviations
  /// (0 turns an error off; all are off by default).
  double gyro_turn_on_bias_sigma = 0.0;      ///< initial gyro bias [rad/s]
  double accel_turn_on_bias_sigma = 0.0;     ///< initial accel bias [m/s^2]
  double gyro_scale_factor_sigma = 0.0;      ///< per-axis gyro scale error [fraction]
  double accel_scale_factor_sigma = 0.0;     ///< per-axis accel scale error [fraction]
  double gyro_misalignment_sigma = 0.0;      ///< off-diagonal gyro axis coupling [rad]
  double accel_misalignment_sigma = 0.0;     ///< off-diagonal accel axis coupling [rad]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("gyro_noise_density", gyro_noise_density);
    a.Field("gyro_bias_random_walk", gyro_bias_random_walk);
    a.Field("accel_noise_density", accel_noise_density);
    a.Field("accel_bias_random_walk", accel_bias_random_walk);
    a.Field("gyro_bias_instability", gyro_bias_instability);
    a.Field("accel_bias_instability", accel_bias_instability);
    a.Field("gyro_turn_on_bias_sigma", gyro_turn_on_bias_sigma);
    a.Field("accel_turn_on_bias_sigma", accel_turn_on_bias_sigma);
    a.Field("gyro_scale_factor_sigma", gyro_scale_factor_sigma);
    a.Field("accel_scale_factor_sigma", accel_scale_factor_sigma);
    a.Field("gyro_misalignment_sigma", gyro_misalignment_sigma);
    a.Field("accel_misalignment_sigma", accel_misalignment_sigma);
  }
  void Validate() const;
};

}  // namespace dve
