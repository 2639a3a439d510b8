#include "sim/scenario/control_config.h"

namespace dve {
namespace {

void RequireEachAtLeast(const std::string& key, const Eigen::Vector3d& v, double minimum) {
  for (int i = 0; i < 3; ++i) RequireAtLeast(key + "[" + std::to_string(i) + "]", v[i], minimum);
}

void RequireEachPositive(const std::string& key, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) RequirePositive(key + "[" + std::to_string(i) + "]", v[i]);
}

}  // namespace

void DisturbanceObserverConfig::Validate() const {
  RequirePositive("velocity_process_sigma", velocity_process_sigma);
  RequirePositive("disturbance_process_sigma", disturbance_process_sigma);
  RequirePositive("velocity_measurement_sigma", velocity_measurement_sigma);
  RequireEachAtLeast("disturbance_limit", disturbance_limit, 0.0);
}

void MpcConfig::Validate() const {
  RequirePositive("mass_kg", mass_kg);
  RequirePositive("roll_time_constant_s", roll_time_constant_s);
  RequirePositive("pitch_time_constant_s", pitch_time_constant_s);
  RequirePositive("roll_gain", roll_gain);
  RequirePositive("pitch_gain", pitch_gain);
  RequireEachAtLeast("drag_coefficients", drag_coefficients, 0.0);
  RequireEachAtLeast("q_position", q_position, 0.0);
  RequireEachAtLeast("q_velocity", q_velocity, 0.0);
  RequireAtLeast("q_roll", q_roll, 0.0);
  RequireAtLeast("q_pitch", q_pitch, 0.0);
  // R > 0 keeps the condensed Hessian positive definite whatever Q is.
  RequireEachPositive("r_input", r_input);
  RequireEachAtLeast("r_delta", r_delta, 0.0);
  RequireInRange("roll_max_deg", roll_max_deg, 1.0, 60.0);
  RequireInRange("pitch_max_deg", pitch_max_deg, 1.0, 60.0);
  RequireAtLeast("thrust_min_m_s2", thrust_min_m_s2, 0.0);
  if (!(thrust_min_m_s2 < kGravity)) {
    throw ConfigError("thrust_min_m_s2", "must be below gravity " + FormatValue(kGravity) +
                                             " so the vehicle can descend, got " +
                                             FormatValue(thrust_min_m_s2));
  }
  RequireFinite("thrust_max_m_s2", thrust_max_m_s2);
  if (!(thrust_max_m_s2 > kGravity)) {
    throw ConfigError("thrust_max_m_s2", "must exceed gravity " + FormatValue(kGravity) +
                                             " so the vehicle can climb, got " +
                                             FormatValue(thrust_max_m_s2));
  }
  RequirePositive("yaw_rate_max_deg_s", yaw_rate_max_deg_s);
  RequireAtLeast("yaw_gain", yaw_gain, 0.0);
  RequireInRange("horizon_steps", horizon_steps, 1, 100);
  RequireInRange("prediction_step_s", prediction_step_s, 1e-3, 1.0);
  RequireInRange("riccati_iterations", riccati_iterations, 1, 100000);
  RequireAtLeast("integrator_gain_xy", integrator_gain_xy, 0.0);
  RequireAtLeast("integrator_gain_z", integrator_gain_z, 0.0);
  RequireAtLeast("integrator_limit_m_s", integrator_limit_m_s, 0.0);
  RequirePositive("antiwindup_ball_m", antiwindup_ball_m);
  ValidateNested("observer", observer);
}

void AttitudeControlConfig::Validate() const {
  RequirePositive("angle_gain", angle_gain);
  RequirePositive("rate_gain", rate_gain);
  RequireAtLeast("rate_integral_gain", rate_integral_gain, 0.0);
  RequireAtLeast("rate_integral_limit", rate_integral_limit, 0.0);
}

void ControlConfig::Validate() const {
  RequireOneOf("feedback", feedback, {"truth", "estimate"});
  ValidateNested("mpc", mpc);
  ValidateNested("attitude", attitude);
}

}  // namespace dve
