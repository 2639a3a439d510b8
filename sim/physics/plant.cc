#include "sim/physics/plant.h"

#include <map>
#include <string>

namespace dve {
namespace {

constexpr const char* kVehicleBody = "vehicle";
constexpr const char* kImuSite = "imu";

Eigen::Vector3d Vec(const mjtNum* v) { return {v[0], v[1], v[2]}; }
Eigen::Quaterniond Quat(const mjtNum* q) { return {q[0], q[1], q[2], q[3]}; }  // w, x, y, z

double RequireNumeric(const MujocoModel& model, const std::string& name) {
  const mjModel* m = model.model();
  const int id = model.RequireId(mjOBJ_NUMERIC, name);
  if (m->numeric_size[id] < 1) {
    throw MujocoError("model " + model.source() + ": numeric '" + name + "' holds no value");
  }
  return m->numeric_data[m->numeric_adr[id]];
}

// Rotors are the actuators rotor_0, rotor_1, ... in that order, each a site transmission
// with a control range [0, max thrust]; their lag comes from two custom numerics.
std::vector<int> FindRotorActuators(const MujocoModel& model, RotorParameters& parameters) {
  const mjModel* m = model.model();
  std::vector<int> ids;
  for (int i = 0;; ++i) {
    const std::string name = "rotor_" + std::to_string(i);
    const int id = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    if (id < 0) break;
    if (m->actuator_trntype[id] != mjTRN_SITE || !m->actuator_ctrllimited[id] ||
        m->actuator_ctrlrange[2 * id] != 0.0) {
      throw MujocoError("model " + model.source() + ": actuator '" + name +
                        "' must act on a site with ctrlrange=\"0 max_thrust\"");
    }
    const double max_thrust = m->actuator_ctrlrange[2 * id + 1];
    if (!ids.empty() && max_thrust != parameters.max_thrust_N) {
      throw MujocoError("model " + model.source() + ": rotors must share one thrust limit");
    }
    parameters.max_thrust_N = max_thrust;
    ids.push_back(id);
  }
  if (ids.empty()) {
    throw MujocoError("model " + model.source() + " has no rotor actuators (rotor_0, ...)");
  }
  parameters.time_constant_up_s = RequireNumeric(model, "rotor_time_constant_up_s");
  parameters.time_constant_down_s = RequireNumeric(model, "rotor_time_constant_down_s");
  return ids;
}

RotorModel MakeRotors(const MujocoModel& model, std::vector<int>& actuators) {
  RotorParameters parameters;
  actuators = FindRotorActuators(model, parameters);
  return RotorModel(static_cast<int>(actuators.size()), parameters);
}

}  // namespace

Plant Plant::Load(const std::vector<std::string>& model_files, TimeNs physics_period_ns) {
  return Plant(MujocoModel::Compose(model_files), physics_period_ns);
}

Plant::Plant(MujocoModel model, TimeNs physics_period_ns)
    : model_(std::move(model)),
      period_ns_(physics_period_ns),
      rotors_(MakeRotors(model_, rotor_actuators_)) {
  if (period_ns_ <= 0) throw MujocoError("physics period must be > 0 ns");
  mjModel* m = model_.model();
  body_id_ = model_.RequireId(mjOBJ_BODY, kVehicleBody);
  if (m->body_jntnum[body_id_] != 1 || m->jnt_type[m->body_jntadr[body_id_]] != mjJNT_FREE) {
    throw MujocoError("model " + model_.source() + ": body 'vehicle' must have exactly one free "
                      "joint");
  }
  const int joint = m->body_jntadr[body_id_];
  qpos_adr_ = m->jnt_qposadr[joint];
  qvel_adr_ = m->jnt_dofadr[joint];
  imu_site_ = model_.RequireId(mjOBJ_SITE, kImuSite);
  if (m->site_bodyid[imu_site_] != body_id_) {
    throw MujocoError("model " + model_.source() + ": site 'imu' must be on body 'vehicle'");
  }
  mass_kg_ = m->body_subtreemass[body_id_];
  m->opt.timestep = ToSeconds(period_ns_);
  Reset(Vec(model_.data()->qpos + qpos_adr_), Quat(model_.data()->qpos + qpos_adr_ + 3));
}

double Plant::HoverThrustN() const {
  return mass_kg_ * Vec(model_.model()->opt.gravity).norm() / RotorCount();
}

void Plant::Reset(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB,
                  const Eigen::VectorXd& rotor_thrust_N) {
  mjModel* m = model_.model();
  mjData* d = model_.data();
  mj_resetData(m, d);
  const Eigen::Quaterniond q = q_WB.normalized();
  for (int k = 0; k < 3; ++k) d->qpos[qpos_adr_ + k] = p_WB[k];
  d->qpos[qpos_adr_ + 3] = q.w();
  d->qpos[qpos_adr_ + 4] = q.x();
  d->qpos[qpos_adr_ + 5] = q.y();
  d->qpos[qpos_adr_ + 6] = q.z();
  tick_ = 0;
  rotors_.Reset(rotor_thrust_N.size() == 0
                    ? Eigen::VectorXd::Constant(RotorCount(), HoverThrustN())
                    : rotor_thrust_N);
  SetTime();
  for (int i = 0; i < RotorCount(); ++i) d->ctrl[rotor_actuators_[i]] = rotors_.thrust_N()[i];
  mj_forward(m, d);
  UpdateTruth(false, {});
}

void Plant::SetRotorCommands(const Eigen::VectorXd& thrust_N) { rotors_.SetCommands(thrust_N); }

void Plant::SetTime() { model_.data()->time = ToSeconds(tick_ * period_ns_); }

void Plant::Step() {
  mjModel* m = model_.model();
  mjData* d = model_.data();
  // The last mj_forward (end of the previous tick, or Reset) computed the accelerations under
  // this tick's rotor thrusts; integrate them, then evaluate the new state. As in mj_step, a
  // non-finite state makes MuJoCo warn (to the log) and reset the data.
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  if (m->opt.integrator == mjINT_RK4) {
    mj_RungeKutta(m, d, 4);
  } else {
    mj_Euler(m, d);
  }
  ++tick_;
  SetTime();
  rotors_.Advance(ToSeconds(period_ns_));
  for (int i = 0; i < RotorCount(); ++i) d->ctrl[rotor_actuators_[i]] = rotors_.thrust_N()[i];
  mj_forward(m, d);
  mj_checkAcc(m, d);
  SetTime();  // a reset by mj_checkAcc would have zeroed it
  UpdateTruth(false, {});
}

void Plant::StepKinematic(const KinematicState& state) {
  mjModel* m = model_.model();
  mjData* d = model_.data();
  const Eigen::Quaterniond q = state.q_WB.normalized();
  for (int k = 0; k < 3; ++k) {
    d->qpos[qpos_adr_ + k] = state.p_WB[k];
    d->qvel[qvel_adr_ + k] = state.v_WB_W[k];
    d->qvel[qvel_adr_ + 3 + k] = state.w_WB_B[k];
  }
  d->qpos[qpos_adr_ + 3] = q.w();
  d->qpos[qpos_adr_ + 4] = q.x();
  d->qpos[qpos_adr_ + 5] = q.y();
  d->qpos[qpos_adr_ + 6] = q.z();
  ++tick_;
  SetTime();
  mj_forward(m, d);
  KinematicState normalized = state;
  normalized.q_WB = q;
  UpdateTruth(true, normalized);
}

void Plant::UpdateTruth(bool from_kinematic, const KinematicState& kinematic) {
  const mjModel* m = model_.model();
  const mjData* d = model_.data();
  TruthState& s = truth_;
  s.t = time_ns();
  if (from_kinematic) {
    s.p_WB = kinematic.p_WB;
    s.q_WB = kinematic.q_WB;
    s.v_WB_W = kinematic.v_WB_W;
    s.w_WB_B = kinematic.w_WB_B;
    s.a_WB_W = kinematic.a_WB_W;
    s.alpha_WB_B = kinematic.alpha_WB_B;
  } else {
    // Free joint: qpos = body origin in W and q_WB; qvel/qacc = linear part in W, angular in B.
    s.p_WB = Vec(d->qpos + qpos_adr_);
    s.q_WB = Quat(d->qpos + qpos_adr_ + 3).normalized();
    s.v_WB_W = Vec(d->qvel + qvel_adr_);
    s.w_WB_B = Vec(d->qvel + qvel_adr_ + 3);
    s.a_WB_W = Vec(d->qacc + qvel_adr_);
    s.alpha_WB_B = Vec(d->qacc + qvel_adr_ + 3);
  }
  // Rigid transport to the IMU site (p_BI, q_BI fixed in B).
  const Eigen::Vector3d p_BI = Vec(m->site_pos + 3 * imu_site_);
  const Eigen::Quaterniond q_BI = Quat(m->site_quat + 4 * imu_site_).normalized();
  const Eigen::Matrix3d R_WB = s.q_WB.toRotationMatrix();
  const Eigen::Vector3d& w = s.w_WB_B;
  s.p_WI = s.p_WB + R_WB * p_BI;
  s.q_WI = s.q_WB * q_BI;
  s.v_WI_W = s.v_WB_W + R_WB * w.cross(p_BI);
  s.a_WI_W = s.a_WB_W + R_WB * (s.alpha_WB_B.cross(p_BI) + w.cross(w.cross(p_BI)));
  s.w_WI_I = q_BI.conjugate() * w;
  s.f_I = s.q_WI.conjugate() * (s.a_WI_W - Vec(m->opt.gravity));
}

std::string Plant::WorldGeomInContact() const {
  const mjModel* m = model_.model();
  const mjData* d = model_.data();
  const int vehicle_root = m->body_rootid[body_id_];
  const auto on_vehicle = [&](int geom) { return m->body_rootid[m->geom_bodyid[geom]] == vehicle_root; };
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& contact = d->contact[i];
    if (contact.dist > 0.0) continue;  // within the margin, not touching
    const bool first = on_vehicle(contact.geom1), second = on_vehicle(contact.geom2);
    if (first == second) continue;
    const int world_geom = first ? contact.geom2 : contact.geom1;
    const char* name = mj_id2name(m, mjOBJ_GEOM, world_geom);
    return name != nullptr ? name : "geom " + std::to_string(world_geom);
  }
  return "";
}

Eigen::Isometry3d Plant::CameraPose(const std::string& camera) const {
  return OpticalCameraPose(model_, model_.RequireId(mjOBJ_CAMERA, camera));
}

Eigen::Isometry3d OpticalCameraPose(const MujocoModel& model, int id) {
  const mjData* d = model.data();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  const Eigen::Matrix3d R_WG =
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->cam_xmat + 9 * id);
  X_WC.linear() = R_WG * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  X_WC.translation() = Vec(d->cam_xpos + 3 * id);
  return X_WC;
}

void Plant::SetCameraPitch(const std::string& camera, double pitch_rad) {
  mjModel* m = model_.model();
  const int camera_id = model_.RequireId(mjOBJ_CAMERA, camera);
  if (m->cam_bodyid[camera_id] != body_id_) {
    throw MujocoError("camera '" + camera + "' is not on body 'vehicle'");
  }
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()));
  auto& nominal = nominal_mount_quats_;
  auto apply = [&](mjtNum* quat, int key) {
    const auto it = nominal.try_emplace(key, Quat(quat)).first;
    const Eigen::Quaterniond q = (tilt * it->second).normalized();
    quat[0] = q.w();
    quat[1] = q.x();
    quat[2] = q.y();
    quat[3] = q.z();
  };
  apply(m->cam_quat + 4 * camera_id, camera_id);
  const int site_id = mj_name2id(m, mjOBJ_SITE, camera.c_str());
  if (site_id >= 0 && m->site_bodyid[site_id] == body_id_) {
    apply(m->site_quat + 4 * site_id, -1 - site_id);  // negative keys: sites
  }
  mj_forward(m, model_.data());
}

}  // namespace dve
