#pragma once

#include <Eigen/Core>
#include <string>

#include "estimator/core/config.h"

namespace dve {

/// Gravity of the world and of the controller's model [m/s^2] (README: frames and units).
inline constexpr double kGravity = 9.81;

/// Disturbance observer of the MPC: a Kalman filter per axis on [velocity, disturbance
/// acceleration] that explains the velocity the linear model did not predict, so a mass or
/// drag error leaves no steady-state offset (offset-free MPC). Noise values are per step of the
/// control period. Defaults: chosen for a 1-2 s disturbance time constant on truth feedback.
struct DisturbanceObserverConfig {
  double velocity_process_sigma = 0.01;     ///< model error on velocity per step [m/s]
  double disturbance_process_sigma = 0.002; ///< random walk of the disturbance per step [m/s^2]
  double velocity_measurement_sigma = 0.02; ///< noise of the fed-back velocity [m/s]
  /// Estimates are clamped to +-these (mav_disturbance_observer firefly) [m/s^2], W axes.
  Eigen::Vector3d disturbance_limit = Eigen::Vector3d(5.0, 5.0, 3.0);

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("velocity_process_sigma", velocity_process_sigma);
    a.Field("disturbance_process_sigma", disturbance_process_sigma);
    a.Field("velocity_measurement_sigma", velocity_measurement_sigma);
    a.Field("disturbance_limit", disturbance_limit);
  }
  void Validate() const;
};

/// Linear MPC position controller (Kamel et al., mav_control_rw mav_linear_mpc). State
/// [p_WB (3), v_WB_W (3), roll, pitch] with roll and pitch in the yaw-aligned frame; inputs
/// [roll command, pitch command, thrust / mass - g]. Defaults: the firefly yaml of
/// mav_linear_mpc, with the attitude model (time constants, gains) matched to this project's
/// attitude loop and the mass of the paper's 2.6 kg hexarotor.
struct MpcConfig {
  double mass_kg = 2.6;                  ///< mass the controller believes [kg]
  double roll_time_constant_s = 0.1;     ///< first-order roll response [s] (firefly 0.25)
  double pitch_time_constant_s = 0.1;    ///< first-order pitch response [s] (firefly 0.255)
  double roll_gain = 1.0;                ///< steady-state roll / roll command (firefly 0.9)
  double pitch_gain = 1.0;               ///< steady-state pitch / pitch command (firefly 0.9)
  Eigen::Vector3d drag_coefficients = Eigen::Vector3d(0.01, 0.01, 0.0);  ///< linear drag [1/s]
  Eigen::Vector3d q_position = Eigen::Vector3d(40.0, 40.0, 60.0);  ///< Q on p [1/m^2]
  Eigen::Vector3d q_velocity = Eigen::Vector3d(20.0, 20.0, 25.0);  ///< Q on v [s^2/m^2]
  double q_roll = 20.0;                  ///< Q on roll [1/rad^2]
  double q_pitch = 20.0;                 ///< Q on pitch [1/rad^2]
  /// R on [roll cmd, pitch cmd, thrust dev] [1/rad^2, 1/rad^2, s^4/m^2].
  Eigen::Vector3d r_input = Eigen::Vector3d(35.0, 35.0, 2.0);
  /// R_delta on the change of the inputs between steps, same units as r_input.
  Eigen::Vector3d r_delta = Eigen::Vector3d(0.3, 0.3, 0.0025);
  double roll_max_deg = 25.0;            ///< |roll command| bound [deg]
  double pitch_max_deg = 25.0;           ///< |pitch command| bound [deg]
  double thrust_min_m_s2 = 5.0;          ///< collective thrust / mass lower bound [m/s^2]
  double thrust_max_m_s2 = 20.0;         ///< collective thrust / mass upper bound [m/s^2]
  double yaw_rate_max_deg_s = 90.0;      ///< |yaw-rate command| bound [deg/s]
  double yaw_gain = 1.8;                 ///< yaw-rate command per yaw error [1/s]
  int horizon_steps = 20;                ///< prediction steps N
  double prediction_step_s = 0.1;        ///< prediction step Ts [s]
  int riccati_iterations = 1000;         ///< iterations of the DARE for the terminal cost
  /// Try the closed-form minimiser first and call ALGLIB only when it violates a bound (the
  /// same solution either way, since the QP is strictly convex); false: ALGLIB every tick.
  bool unconstrained_first = true;
  bool enable_offset_free = true;        ///< feed the disturbance observer's estimate
  bool enable_integrator = true;         ///< integral action on the position error
  double integrator_gain_xy = 0.2;       ///< Ki on x, y [1/s^2]
  double integrator_gain_z = 0.3;        ///< Ki on z [1/s^2]
  double integrator_limit_m_s = 2.0;     ///< clamp of each integral of position error [m s]
  double antiwindup_ball_m = 0.4;        ///< integral reset when |p_ref - p| exceeds this [m]
  DisturbanceObserverConfig observer;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("mass_kg", mass_kg);
    a.Field("roll_time_constant_s", roll_time_constant_s);
    a.Field("pitch_time_constant_s", pitch_time_constant_s);
    a.Field("roll_gain", roll_gain);
    a.Field("pitch_gain", pitch_gain);
    a.Field("drag_coefficients", drag_coefficients);
    a.Field("q_position", q_position);
    a.Field("q_velocity", q_velocity);
    a.Field("q_roll", q_roll);
    a.Field("q_pitch", q_pitch);
    a.Field("r_input", r_input);
    a.Field("r_delta", r_delta);
    a.Field("roll_max_deg", roll_max_deg);
    a.Field("pitch_max_deg", pitch_max_deg);
    a.Field("thrust_min_m_s2", thrust_min_m_s2);
    a.Field("thrust_max_m_s2", thrust_max_m_s2);
    a.Field("yaw_rate_max_deg_s", yaw_rate_max_deg_s);
    a.Field("yaw_gain", yaw_gain);
    a.Field("horizon_steps", horizon_steps);
    a.Field("prediction_step_s", prediction_step_s);
    a.Field("riccati_iterations", riccati_iterations);
    a.Field("unconstrained_first", unconstrained_first);
    a.Field("enable_offset_free", enable_offset_free);
    a.Field("enable_integrator", enable_integrator);
    a.Field("integrator_gain_xy", integrator_gain_xy);
    a.Field("integrator_gain_z", integrator_gain_z);
    a.Field("integrator_limit_m_s", integrator_limit_m_s);
    a.Field("antiwindup_ball_m", antiwindup_ball_m);
    a.Field("observer", observer);
  }
  void Validate() const;
};

/// Attitude loop and mixer at the physics rate, standing in for the Pixhawk: roll and pitch
/// angle control, yaw-rate control, a body-rate loop with integral action, and allocation to
/// the rotors. The closed roll/pitch response is close to first order with time constant
/// 1 / angle_gain, which is what MpcConfig's time constants describe.
struct AttitudeControlConfig {
  double angle_gain = 10.0;        ///< roll/pitch angle error -> angle rate [1/s]
  double rate_gain = 40.0;         ///< body-rate error -> angular acceleration [1/s]
  double rate_integral_gain = 20.0;   ///< integral of body-rate error -> angular accel [1/s^2]
  double rate_integral_limit = 0.5;   ///< clamp of each integral of rate error [rad]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("angle_gain", angle_gain);
    a.Field("rate_gain", rate_gain);
    a.Field("rate_integral_gain", rate_integral_gain);
    a.Field("rate_integral_limit", rate_integral_limit);
  }
  void Validate() const;
};

/// The flight controller: what it is fed and how it is tuned.
struct ControlConfig {
  /// What the position controller reads: "truth" (the plant's true state, for controller
  /// tests) or "estimate" (the estimator under test, fed by the simulated IMU and RGB-D
  /// camera; truth is still recorded for scoring).
  std::string feedback = "truth";
  MpcConfig mpc;
  AttitudeControlConfig attitude;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("feedback", feedback);
    a.Field("mpc", mpc);
    a.Field("attitude", attitude);
  }
  void Validate() const;
};

}  // namespace dve
