#include "estimator/filter/bearing.h"

#include <algorithm>
#include <cmath>

#include "estimator/core/so3.h"

namespace dve::filter {

Eigen::Vector3d BearingVector(double alpha, double beta) {
  return {std::sin(alpha) * std::cos(beta), std::sin(beta), std::cos(alpha) * std::cos(beta)};
}

Eigen::Vector2d BearingAngles(const Eigen::Vector3d& direction_C) {
  const Eigen::Vector3d mu = direction_C.normalized();
  return {std::atan2(mu.x(), mu.z()), std::asin(std::clamp(mu.y(), -1.0, 1.0))};
}

PixelPrediction ProjectBearing(const CameraIntrinsics& intrinsics, double alpha, double beta) {
  PixelPrediction out;
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), tb = std::tan(beta);
  if (!(ca > 1e-6) || !(cb > 1e-6)) return out;
  // u = fx tan(alpha) + cx,  v = fy tan(beta) / cos(alpha) + cy  (mu_x / mu_z and mu_y / mu_z).
  const double ta = sa / ca;
  out.valid = true;
  out.uv_px = {intrinsics.fx * ta + intrinsics.cx, intrinsics.fy * tb / ca + intrinsics.cy};
  out.d_bearing(0, 0) = intrinsics.fx / (ca * ca);
  out.d_bearing(0, 1) = 0.0;
  out.d_bearing(1, 0) = intrinsics.fy * tb * sa / (ca * ca);
  out.d_bearing(1, 1) = intrinsics.fy / (cb * cb * ca);
  return out;
}

BearingFromPixel UnprojectPixel(const CameraIntrinsics& intrinsics, const Eigen::Vector2d& uv_px) {
  // Ray (x, y, 1): alpha = atan(x), beta = atan2(y, sqrt(1 + x^2)).
  const double x = (uv_px.x() - intrinsics.cx) / intrinsics.fx;
  const double y = (uv_px.y() - intrinsics.cy) / intrinsics.fy;
  const double r2 = 1.0 + x * x;
  const double r = std::sqrt(r2);
  BearingFromPixel out;
  out.angles = {std::atan(x), std::atan2(y, r)};
  const double n2 = r2 + y * y;
  Eigen::Matrix2d d_xy;  // d(alpha, beta) / d(x, y)
  d_xy(0, 0) = 1.0 / r2;
  d_xy(0, 1) = 0.0;
  d_xy(1, 0) = -y * x / (r * n2);
  d_xy(1, 1) = r / n2;
  out.d_pixel = d_xy * Eigen::Vector2d(1.0 / intrinsics.fx, 1.0 / intrinsics.fy).asDiagonal();
  return out;
}

FeatureRate FeatureDynamics(const Eigen::Vector3d& feature, const Eigen::Vector3d& v_C,
                            const Eigen::Vector3d& w_C) {
  const double alpha = feature[0], beta = feature[1], rho = feature[2];
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  const Eigen::Vector3d mu(sa * cb, sb, ca * cb);
  // Unit tangents: d mu / d alpha = cb * e_a, d mu / d beta = e_b.
  const Eigen::Vector3d e_a(ca, 0.0, -sa);
  const Eigen::Vector3d e_b(-sa * sb, cb, -ca * sb);
  const Eigen::Vector3d de_a_da(-sa, 0.0, -ca);
  const Eigen::Vector3d de_b_da(-ca * sb, 0.0, sa * sb);
  const Eigen::Vector3d de_b_db = -mu;

  // mu' = mu x w_C - rho (I - mu mu^T) v_C,  rho' = rho^2 mu^T v_C.
  const double mu_v = mu.dot(v_C);
  const Eigen::Vector3d v_perp = v_C - mu * mu_v;
  const Eigen::Vector3d mu_dot = mu.cross(w_C) - rho * v_perp;
  const Eigen::Matrix3d dmudot_dmu =
      -so3::Hat(w_C) + rho * (mu_v * Eigen::Matrix3d::Identity() + mu * v_C.transpose());
  const Eigen::Vector3d dmudot_da = dmudot_dmu * (cb * e_a);
  const Eigen::Vector3d dmudot_db = dmudot_dmu * e_b;
  const Eigen::Vector3d dmudot_drho = -v_perp;
  const Eigen::Matrix3d dmudot_dv = -rho * (Eigen::Matrix3d::Identity() - mu * mu.transpose());
  const Eigen::Matrix3d dmudot_dw = so3::Hat(mu);

  FeatureRate out;
  const double ea_mudot = e_a.dot(mu_dot);
  out.rate[0] = ea_mudot / cb;
  out.rate[1] = e_b.dot(mu_dot);
  out.rate[2] = rho * rho * mu_v;

  out.d_feature(0, 0) = (de_a_da.dot(mu_dot) + e_a.dot(dmudot_da)) / cb;
  out.d_feature(0, 1) = e_a.dot(dmudot_db) / cb + ea_mudot * sb / (cb * cb);
  out.d_feature(0, 2) = e_a.dot(dmudot_drho) / cb;
  out.d_feature(1, 0) = de_b_da.dot(mu_dot) + e_b.dot(dmudot_da);
  out.d_feature(1, 1) = de_b_db.dot(mu_dot) + e_b.dot(dmudot_db);
  out.d_feature(1, 2) = e_b.dot(dmudot_drho);
  out.d_feature(2, 0) = rho * rho * v_C.dot(cb * e_a);
  out.d_feature(2, 1) = rho * rho * v_C.dot(e_b);
  out.d_feature(2, 2) = 2.0 * rho * mu_v;

  out.d_v_C.row(0) = e_a.transpose() * dmudot_dv / cb;
  out.d_v_C.row(1) = e_b.transpose() * dmudot_dv;
  out.d_v_C.row(2) = rho * rho * mu.transpose();
  out.d_w_C.row(0) = e_a.transpose() * dmudot_dw / cb;
  out.d_w_C.row(1) = e_b.transpose() * dmudot_dw;
  out.d_w_C.row(2).setZero();
  return out;
}

}  // namespace dve::filter
