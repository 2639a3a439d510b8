#include "sim/loop/vehicle_geometry.h"

#include <string>

namespace dve {
namespace {

Eigen::Quaterniond Quat(const mjtNum* q) { return {q[0], q[1], q[2], q[3]}; }  // w, x, y, z

}  // namespace

MultirotorGeometry VehicleGeometry(const Plant& plant) {
  const mjModel* m = plant.mujoco().model();
  const int body = plant.mujoco().RequireId(mjOBJ_BODY, "vehicle");
  MultirotorGeometry g;
  g.mass_kg = plant.MassKg();
  // body_inertia is the diagonal in the body's inertial frame (body_iquat relative to B).
  const Eigen::Matrix3d R_BInertial =
      Quat(m->body_iquat + 4 * body).normalized().toRotationMatrix();
  const Eigen::Vector3d diagonal(m->body_inertia[3 * body], m->body_inertia[3 * body + 1],
                                 m->body_inertia[3 * body + 2]);
  g.inertia_B = R_BInertial * diagonal.asDiagonal() * R_BInertial.transpose();
  for (int i = 0; i < plant.RotorCount(); ++i) {
    const int actuator = plant.mujoco().RequireId(mjOBJ_ACTUATOR, "rotor_" + std::to_string(i));
    const int site = m->actuator_trnid[2 * actuator];
    RotorGeometry rotor;
    rotor.p_B = Eigen::Vector3d(m->site_pos[3 * site], m->site_pos[3 * site + 1],
                                m->site_pos[3 * site + 2]);
    rotor.axis_B = Quat(m->site_quat + 4 * site).normalized() * Eigen::Vector3d::UnitZ();
    // Gear (0 0 1 0 0 c): thrust along the site's z and torque c about it, per unit control.
    rotor.reaction_torque_per_newton = m->actuator_gear[6 * actuator + 5];
    rotor.thrust_min_N = 0.0;
    rotor.thrust_max_N = plant.rotors().parameters().max_thrust_N;
    g.rotors.push_back(rotor);
  }
  return g;
}

}  // namespace dve
