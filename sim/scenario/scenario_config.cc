#include "sim/scenario/scenario_config.h"

#include <cmath>

#include "estimator/core/imu_flicker.h"

namespace dve {
namespace {

// A rate whose period is not a whole number of nanoseconds would make firing times drift
// against offset + k * period; 1e-6 ns absorbs the rounding of 1e9 / rate in double.
void RequireWholeNanosecondPeriod(const std::string& key, double rate_hz) {
  const double period_ns = 1e9 / rate_hz;
  if (std::fabs(period_ns - std::round(period_ns)) > 1e-6) {
    throw ConfigError(key, "period 1/" + FormatValue(rate_hz) +
                               " s is not a whole number of nanoseconds");
  }
}

}  // namespace

void ImuConfig::Validate() const {
  RequireAtLeast("gyro_noise_density", gyro_noise_density, 0.0);
  RequireAtLeast("gyro_bias_random_walk", gyro_bias_random_walk, 0.0);
  RequireAtLeast("accel_noise_density", accel_noise_density, 0.0);
  RequireAtLeast("accel_bias_random_walk", accel_bias_random_walk, 0.0);
  RequireAtLeast("gyro_bias_instability", gyro_bias_instability, 0.0);
  RequireAtLeast("accel_bias_instability", accel_bias_instability, 0.0);
  const auto require_above_floor = [](const std::string& key, double instability, double n,
                                      double k) {
    const double floor = AllanFloorWithoutFlicker(n, k);
    if (instability > 0.0 && !(instability > floor)) {
      throw ConfigError(key, "must exceed the Allan minimum that the noise density and bias "
                             "random walk already give, " + FormatValue(floor) + ", got " +
                             FormatValue(instability));
    }
  };
  require_above_floor("gyro_bias_instability", gyro_bias_instability, gyro_noise_density,
                      gyro_bias_random_walk);
  require_above_floor("accel_bias_instability", accel_bias_instability, accel_noise_density,
                      accel_bias_random_walk);
  RequireAtLeast("gyro_turn_on_bias_sigma", gyro_turn_on_bias_sigma, 0.0);
  RequireAtLeast("accel_turn_on_bias_sigma", accel_turn_on_bias_sigma, 0.0);
  RequireInRange("gyro_scale_factor_sigma", gyro_scale_factor_sigma, 0.0, 0.1);
  RequireInRange("accel_scale_factor_sigma", accel_scale_factor_sigma, 0.0, 0.1);
  RequireInRange("gyro_misalignment_sigma", gyro_misalignment_sigma, 0.0, 0.1);
  RequireInRange("accel_misalignment_sigma", accel_misalignment_sigma, 0.0, 0.1);
}

void CameraTimingConfig::Validate() const {
  RequireInRange("row_readout_s", row_readout_s, 0.0, 1e-3);
  RequireInRange("time_offset_s", time_offset_s, 0.0, 1.0);
  RequireInRange("timestamp_jitter_s", timestamp_jitter_s, 0.0, 1.0);
  RequireInRange("drop_probability", drop_probability, 0.0, 1.0);
}

void RatesConfig::Validate() const {
  const std::pair<const char*, double> rates[] = {
      {"physics_hz", physics_hz}, {"imu_hz", imu_hz},
      {"camera_hz", camera_hz},   {"control_hz", control_hz}};
  for (const auto& [key, rate] : rates) {
    RequireInRange(key, rate, 0.01, 100000.0);
    RequireWholeNanosecondPeriod(key, rate);
  }
  for (const auto& [key, rate] : rates) {
    if (PeriodNs(rate) % physics_period_ns() != 0) {
      throw ConfigError(key, FormatValue(rate) + " Hz is not the physics rate " +
                                 FormatValue(physics_hz) + " Hz divided by a whole number");
    }
  }
}

void SensorsConfig::Validate() const {
  ValidateNested("imu", imu);
  ValidateNested("camera", camera);
  ValidateNested("camera_timing", camera_timing);
  ValidateNested("depth", depth);
}

void Scenario::Validate() const {
  if (name.empty()) throw ConfigError("name", "must not be empty");
  for (const char c : name) {
    const bool allowed = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!allowed) {
      throw ConfigError("name", "may hold only a-z, 0-9 and '_', got '" + name + "'");
    }
  }
  RequireInRange("duration_s", duration_s, 1e-3, 1e6);
  ValidateNested("rates", rates);
  ValidateNested("world", world);
  ValidateNested("render", render);
  ValidateNested("sensors", sensors);
  ValidateNested("control", control);
  ValidateNested("reference", reference);
  ValidateNested("pass_criteria", pass_criteria);
  ValidateNested("outcome", outcome);
  ValidateNested("estimator", estimator);
  ValidateNested("mapping", mapping);
  // A late frame reaches the estimator at its stamp (OnboardEstimation): before the next
  // frame is captured, so that frames stay in order and one waits at a time.
  const CameraTimingConfig& timing = sensors.camera_timing;
  if (timing.time_offset_s + timing.timestamp_jitter_s >= 1.0 / rates.camera_hz) {
    throw ConfigError("sensors.camera_timing.timestamp_jitter_s",
                      "time_offset_s + timestamp_jitter_s must be below the camera period 1/" +
                          FormatValue(rates.camera_hz) + " s, got " +
                          FormatValue(timing.time_offset_s + timing.timestamp_jitter_s));
  }
  if (pass_criteria.map_accuracy_p90_max_m > 0.0 && !mapping.enabled) {
    throw ConfigError("pass_criteria.map_accuracy_p90_max_m",
                      "needs mapping.enabled: true (the run builds no map to score)");
  }
}

}  // namespace dve
