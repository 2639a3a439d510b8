#pragma once

#include "estimator/core/config.h"
#include "estimator/core/time.h"

namespace dve {

/// Rates of the multi-rate loop [Hz]. Every period must be a whole number of nanoseconds and a
/// whole number of physics ticks, so that firing times are exact integers (DESIGN: time).
/// Defaults: the paper's 200 Hz IMU and 10 Hz RGB-D camera, a 100 Hz MPC, 1 kHz physics.
struct RatesConfig {
  double physics_hz = 1000.0;  ///< plant integration rate [Hz]
  double imu_hz = 200.0;       ///< IMU sample rate [Hz]
  double camera_hz = 10.0;     ///< RGB-D frame rate [Hz]
  double control_hz = 100.0;   ///< position controller rate [Hz]

  TimeNs physics_period_ns() const { return PeriodNs(physics_hz); }
  TimeNs imu_period_ns() const { return PeriodNs(imu_hz); }
  TimeNs camera_period_ns() const { return PeriodNs(camera_hz); }
  TimeNs control_period_ns() const { return PeriodNs(control_hz); }

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("physics_hz", physics_hz);
    a.Field("imu_hz", imu_hz);
    a.Field("camera_hz", camera_hz);
    a.Field("control_hz", control_hz);
  }
  void Validate() const;
};

}  // namespace dve
