#include "estimator/filter/propagation.h"

#include <cmath>

#include "estimator/core/so3.h"
#include "estimator/filter/bearing.h"

namespace dve::filter {

using Eigen::Matrix3d;
using Eigen::Vector3d;

void PropagateMean(const ImuInterval& imu, const CameraMount& mount, double gravity,
                   FilterState& state, PropagationJacobians* jacobians) {
  NavState& nav = state.nav;
  const double dt = imu.dt;
  const Vector3d w = imu.w_m - nav.b_g;
  const Vector3d f = imu.f_m - nav.b_a;
  const Matrix3d R = nav.q_WI.toRotationMatrix();
  const Vector3d g_W(0.0, 0.0, -gravity);
  const Vector3d g_I = R.transpose() * g_W;
  const Vector3d v = nav.v_I;
  const Matrix3d R_CI = mount.R_IC.transpose();
  const Vector3d v_C = R_CI * (v + w.cross(mount.p_IC));
  const Vector3d w_C = R_CI * w;

  // Half-step and full-step rotations of the interval.
  const Matrix3d E_half = so3::Exp(0.5 * dt * w).toRotationMatrix();
  const Matrix3d E_full = so3::Exp(dt * w).toRotationMatrix();
  const Vector3d f_mid = E_half * f;  // specific force in the start frame, at mid-interval
  const Vector3d X = v + dt * (f_mid + g_I);

  if (jacobians != nullptr) {
    auto& J = jacobians->nav;
    // d Exp(phi) a / d phi = -Exp(phi) [a]x Jr(phi): for f_mid (phi = dt w / 2) and for
    // E_full^T X = Exp(-dt w) X (X held fixed).
    const Matrix3d dfmid_dw = -E_half * so3::Hat(f) * so3::RightJacobian(0.5 * dt * w) * (0.5 * dt);
    const Matrix3d Et = E_full.transpose();
    const Matrix3d dvrot_dw = Et * so3::Hat(X) * so3::RightJacobian(-dt * w) * dt;
    J.setIdentity();
    J.block<3, 3>(kPos, kAtt) = -dt * R * so3::Hat(v) - 0.5 * dt * dt * R * so3::Hat(f_mid);
    J.block<3, 3>(kPos, kVel) = dt * R;
    J.block<3, 3>(kPos, kBg) = -0.5 * dt * dt * R * dfmid_dw;
    J.block<3, 3>(kPos, kBa) = -0.5 * dt * dt * R * E_half;
    J.block<3, 3>(kAtt, kAtt) = Et;
    const Matrix3d att_d_w = dt * so3::RightJacobian(w * dt);
    J.block<3, 3>(kAtt, kBg) = -att_d_w;
    J.block<3, 3>(kVel, kAtt) = dt * Et * so3::Hat(g_I);
    J.block<3, 3>(kVel, kVel) = Et;
    const Matrix3d vel_d_w = dvrot_dw + dt * Et * dfmid_dw;
    J.block<3, 3>(kVel, kBg) = -vel_d_w;
    J.block<3, 3>(kVel, kBa) = -dt * Et * E_half;

    auto& Jw = jacobians->nav_d_w;
    Jw.setZero();
    Jw.block<3, 3>(kPos, 0) = 0.5 * dt * dt * R * dfmid_dw;
    Jw.block<3, 3>(kAtt, 0) = att_d_w;
    Jw.block<3, 3>(kVel, 0) = vel_d_w;
    auto& Jf = jacobians->nav_d_f;
    Jf.setZero();
    Jf.block<3, 3>(kPos, 0) = 0.5 * dt * dt * R * E_half;
    Jf.block<3, 3>(kVel, 0) = dt * Et * E_half;
    jacobians->features.resize(state.slots.size());
  }

  const Matrix3d dvC_dbg = R_CI * so3::Hat(mount.p_IC);
  for (std::size_t i = 0; i < state.slots.size(); ++i) {
    FeatureSlot& slot = state.slots[i];
    if (!slot.active) continue;
    const FeatureRate rate = FeatureDynamics(slot.x, v_C, w_C);
    if (jacobians != nullptr) {
      auto& blocks = jacobians->features[i];
      blocks.d_self = Matrix3d::Identity() + dt * rate.d_feature;
      blocks.d_v = dt * rate.d_v_C * R_CI;
      blocks.d_bg = dt * (rate.d_v_C * dvC_dbg - rate.d_w_C * R_CI);
    }
    slot.x += dt * rate.rate;
  }

  nav.p_WI += dt * (R * v) + 0.5 * dt * dt * (R * f_mid + g_W);
  nav.q_WI = (nav.q_WI * so3::Exp(w * dt)).normalized();
  nav.v_I = E_full.transpose() * X;
}

void PropagateCovariance(const PropagationJacobians& jacobians, const FilterState& state,
                         const FilterImuNoiseConfig& noise, const FilterFeatureConfig& features,
                         double dt, Eigen::MatrixXd& P, PropagationWorkspace& workspace) {
  const int n = static_cast<int>(P.rows());
  Eigen::MatrixXd& A = workspace.scratch;
  A.resize(n, n);
  const auto& F = jacobians.nav;

  // A = P Phi^T, column blocks.
  A.leftCols<kNavDim>().noalias() = P.leftCols<kNavDim>() * F.transpose();
  for (int i = 0; i < state.max_features(); ++i) {
    const int c = FeatureIndex(i);
    if (!state.slots[i].active) {
      A.middleCols<3>(c).setZero();
      continue;
    }
    const auto& b = jacobians.features[i];
    A.middleCols<3>(c).noalias() = P.middleCols<3>(c) * b.d_self.transpose();
    A.middleCols<3>(c).noalias() += P.middleCols<3>(kVel) * b.d_v.transpose();
    A.middleCols<3>(c).noalias() += P.middleCols<3>(kBg) * b.d_bg.transpose();
  }
  // P = Phi A, row blocks.
  P.topRows<kNavDim>().noalias() = F * A.topRows<kNavDim>();
  for (int i = 0; i < state.max_features(); ++i) {
    const int r = FeatureIndex(i);
    if (!state.slots[i].active) {
      P.middleRows<3>(r).setZero();
      continue;
    }
    const auto& b = jacobians.features[i];
    P.middleRows<3>(r).noalias() = b.d_self * A.middleRows<3>(r);
    P.middleRows<3>(r).noalias() += b.d_v * A.middleRows<3>(kVel);
    P.middleRows<3>(r).noalias() += b.d_bg * A.middleRows<3>(kBg);
  }

  // Gyro white noise reaches attitude, velocity and every feature: a rank-3 term.
  Eigen::MatrixXd& G = workspace.noise_input;
  G.setZero(n, 3);
  G.topRows<kNavDim>() = jacobians.nav_d_w;
  for (int i = 0; i < state.max_features(); ++i) {
    // d x_i' / d w_m = -d x_i' / d b_g, the same sign convention as nav_d_w.
    if (state.slots[i].active) G.middleRows<3>(FeatureIndex(i)) = -jacobians.features[i].d_bg;
  }
  G *= noise.gyro_noise_density / std::sqrt(dt);  // per-sample sigma of the gyro noise
  P.noalias() += G * G.transpose();
  // Accel white noise reaches position and velocity only.
  const double accel_var = noise.accel_noise_density * noise.accel_noise_density / dt;
  P.topLeftCorner<kNavDim, kNavDim>().noalias() +=
      (accel_var * jacobians.nav_d_f) * jacobians.nav_d_f.transpose();
  // Random walks.
  const double bg_var = noise.gyro_bias_random_walk * noise.gyro_bias_random_walk * dt;
  const double ba_var = noise.accel_bias_random_walk * noise.accel_bias_random_walk * dt;
  const double bearing_var = features.bearing_random_walk * features.bearing_random_walk * dt;
  const double rho_var =
      features.inverse_depth_random_walk * features.inverse_depth_random_walk * dt;
  for (int k = 0; k < 3; ++k) {
    P(kBg + k, kBg + k) += bg_var;
    P(kBa + k, kBa + k) += ba_var;
  }
  for (int i = 0; i < state.max_features(); ++i) {
    if (!state.slots[i].active) continue;
    const int r = FeatureIndex(i);
    P(r, r) += bearing_var;
    P(r + 1, r + 1) += bearing_var;
    P(r + 2, r + 2) += rho_var;
  }
}

void Propagate(const ImuInterval& imu, const CameraMount& mount, const FilterConfig& config,
               FilterState& state, PropagationWorkspace& workspace) {
  PropagateMean(imu, mount, config.gravity, state, &workspace.jacobians);
  PropagateCovariance(workspace.jacobians, state, config.imu_noise, config.features, imu.dt,
                      state.covariance, workspace);
}

}  // namespace dve::filter
