#pragma once

#include <Eigen/Core>
#include <vector>

namespace dve {

/// One thrust-producing rotor, as the allocation sees it.
struct RotorGeometry {
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();          ///< thrust point in B [m]
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitZ();      ///< thrust direction in B (unit)
  double reaction_torque_per_newton = 0.0;  ///< torque about axis_B per N of thrust [m] (spin sign)
  double thrust_min_N = 0.0;                ///< lowest thrust it can give [N]
  double thrust_max_N = 0.0;                ///< highest thrust it can give [N]
};

/// The rigid-body facts the attitude loop needs.
struct MultirotorGeometry {
  double mass_kg = 0.0;                                  ///< total mass [kg]
  Eigen::Matrix3d inertia_B = Eigen::Matrix3d::Identity();  ///< about the CoM, in B [kg m^2]
  std::vector<RotorGeometry> rotors;
};

/// A wrench request and what the rotors could deliver of it.
struct MixerResult {
  Eigen::VectorXd thrusts_N;     ///< per rotor [N], within its limits
  bool yaw_reduced = false;      ///< yaw torque was cut to fit the limits
  bool tilt_reduced = false;     ///< roll/pitch torque was cut as well
  bool clamped = false;          ///< the final clamp changed a rotor (collective not held)
};

/// Allocates collective thrust along z_B and body torques to the rotors by the pseudo-inverse
/// of the allocation matrix. When a rotor would leave its range, the mixer gives up, in order,
/// yaw torque, then collective thrust (shifting all rotors together), then roll/pitch torque:
/// attitude matters more than heading, and tilt more than climb rate.
class Mixer {
 public:
  explicit Mixer(const MultirotorGeometry& geometry);

  /// `thrust_N` along z_B [N]; `torque_B` about the CoM in B [N m].
  MixerResult Mix(double thrust_N, const Eigen::Vector3d& torque_B) const;

  /// Wrench [thrust along z_B; torque_B] that rotor thrusts produce.
  Eigen::Vector4d Wrench(const Eigen::VectorXd& thrusts_N) const;

 private:
  Eigen::MatrixXd allocation_;  // 4 x rotors: [F_z; tau_x; tau_y; tau_z] per newton
  Eigen::MatrixXd inverse_;     // rotors x 4
  Eigen::VectorXd lower_, upper_;
};

}  // namespace dve
