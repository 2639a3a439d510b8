#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "estimator/core/time.h"
#include "sim/physics/mujoco_model.h"
#include "sim/physics/rotor_model.h"
#include "sim/physics/truth_state.h"

/// The MuJoCo plant: world + vehicle, stepped at a fixed physics rate, driven by per-rotor
/// thrust commands, reporting ground truth.
///
/// Typical use (models/README.md describes the vehicle contract the plant relies on):
///
///   Plant plant = Plant::Load({"models/dark_room.xml", "models/hexarotor.xml"}, 1'000'000);
///   plant.Reset({0, 0, 1.2}, Eigen::Quaterniond::Identity());   // rotors start at hover
///   for (...) {
///     plant.SetRotorCommands(thrust_N);   // held until changed (zero-order hold)
///     plant.Step();                       // one physics tick
///     const TruthState& truth = plant.Truth();
///   }
///
/// Time: the plant counts ticks; t = tick * physics_period_ns, and MuJoCo's d->time is set from
/// that integer count after every tick (never accumulated in floating point).
///
/// Dynamics per tick: the rotor thrusts of the tick start are applied as actuator forces
/// (thrust along each rotor site's z, reaction torque from the actuator gear), MuJoCo integrates
/// one step, then the rotor lag advances one tick toward the held command (RotorModel).
///
/// Kinematic mode (hand-held paths): StepKinematic(state) advances the clock one tick and
/// places the vehicle at `state` (pose, velocities, accelerations) without integrating forces;
/// Truth() then reports exactly that motion, carried rigidly to the IMU site. Rotor commands
/// are ignored while kinematic. Step() and StepKinematic() may be mixed.
namespace dve {

/// Pose in W of camera `camera_id`'s OpenCV optical frame C (x right, y down, z forward), from
/// MuJoCo's camera frame G (looks along -z, y up): R_WC = R_WG * diag(1, -1, -1). The one
/// place this rotation is written. Uses the model's last mj_forward (or mj_kinematics).
Eigen::Isometry3d OpticalCameraPose(const MujocoModel& model, int camera_id);

class Plant {
 public:
  /// Composes the MJCF files (world first, then vehicle; MujocoModel::Compose) and prepares
  /// the vehicle. `physics_period_ns` is the tick (1 ms = 1 kHz by default in scenarios).
  static Plant Load(const std::vector<std::string>& model_files, TimeNs physics_period_ns);

  /// Takes a loaded model holding a vehicle that follows the contract in models/README.md.
  Plant(MujocoModel model, TimeNs physics_period_ns);

  /// Places the vehicle at rest at (p_WB, q_WB), resets the clock to tick 0, and sets every
  /// rotor's thrust and command to `rotor_thrust_N`, or to HoverThrustN() when it is empty.
  void Reset(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB,
             const Eigen::VectorXd& rotor_thrust_N = Eigen::VectorXd());

  /// Commanded thrust per rotor [N], in rotor order rotor_0..rotor_{n-1}; clamped to
  /// [0, max_thrust_N]. Held until the next call.
  void SetRotorCommands(const Eigen::VectorXd& thrust_N);
  /// Advances one physics tick under the held rotor commands.
  void Step();
  /// Advances one physics tick and places the vehicle at `state` (kinematic mode).
  void StepKinematic(const KinematicState& state);

  /// Truth at the present tick.
  const TruthState& Truth() const { return truth_; }
  TimeNs time_ns() const { return tick_ * period_ns_; }
  std::int64_t tick() const { return tick_; }
  TimeNs physics_period_ns() const { return period_ns_; }

  int RotorCount() const { return rotors_.count(); }
  const RotorModel& rotors() const { return rotors_; }
  /// Thrust per rotor that balances gravity with the body level [N]: m |g| / n.
  double HoverThrustN() const;
  double MassKg() const { return mass_kg_; }

  /// The name of a world geom that a geom of the vehicle touches at the present tick (MuJoCo's
  /// contacts of the last step), or "" when none does. An unnamed geom is named "geom <id>".
  std::string WorldGeomInContact() const;

  /// Pose of a camera's OpenCV optical frame C in W (OpticalCameraPose).
  Eigen::Isometry3d CameraPose(const std::string& camera) const;
  /// Tilts a camera of the vehicle (and its same-named site, if any) by `pitch_rad` about the
  /// body y axis from the model's mounting; positive pitches the view down. Idempotent.
  void SetCameraPitch(const std::string& camera, double pitch_rad);

  MujocoModel& mujoco() { return model_; }
  const MujocoModel& mujoco() const { return model_; }

 private:
  void UpdateTruth(bool from_kinematic, const KinematicState& kinematic);
  void SetTime();

  MujocoModel model_;
  TimeNs period_ns_;
  std::int64_t tick_ = 0;
  std::vector<int> rotor_actuators_;  ///< actuator ids of rotor_0.. (filled before rotors_)
  RotorModel rotors_;
  int body_id_ = -1;
  int qpos_adr_ = -1;  ///< free joint: 3 position + 4 quaternion (w, x, y, z)
  int qvel_adr_ = -1;  ///< free joint: 3 linear (in W) + 3 angular (in B)
  int imu_site_ = -1;
  double mass_kg_ = 0.0;
  TruthState truth_;
  /// Model mounting of cameras (key id) and sites (key -1 - id) that SetCameraPitch tilted.
  std::map<int, Eigen::Quaterniond> nominal_mount_quats_;
};

}  // namespace dve
