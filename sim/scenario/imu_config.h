#pragma once

#include "estimator/core/config.h"

namespace dve {

/// Noise of a strapdown IMU in the Kalibr continuous-time model (per axis, frame I).
/// Defaults: VectorNav VN-100 figures as quoted in public configurations (datasheet:
/// 0.0035 deg/s/sqrt(Hz) and 0.14 mg/sqrt(Hz)); the gyro bias random walk is an assumption
/// chosen so the bias wanders by about the quoted 10 deg/h in-run stability over 100 s.
struct ImuConfig {
  double gyro_noise_density = 6.11e-5;       ///< sigma_g [rad/s/sqrt(Hz)]
  double gyro_bias_random_walk = 4.0e-6;     ///< sigma_bg [rad/s^2/sqrt(Hz)]
  double accel_noise_density = 1.37e-3;      ///< sigma_a [m/s^2/sqrt(Hz)]
  double accel_bias_random_walk = 5.0e-5;    ///< sigma_ba [m/s^3/sqrt(Hz)]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("gyro_noise_density", gyro_noise_density);
    a.Field("gyro_bias_random_walk", gyro_bias_random_walk);
    a.Field("accel_noise_density", accel_noise_density);
    a.Field("accel_bias_random_walk", accel_bias_random_walk);
  }
  void Validate() const;
};

}  // namespace dve
