#include "estimator/core/so3.h"

#include <algorithm>
#include <cmath>

namespace dve::so3 {
namespace {

// Below this angle [rad] the closed forms lose precision (they divide by powers of theta);
// the Taylor series used instead are accurate to O(theta^2) relative, i.e. to ~1e-12 here.
constexpr double kSmallAngle = 1e-6;

}  // namespace

Eigen::Matrix3d Hat(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(),
       a.z(), 0.0, -a.x(),
       -a.y(), a.x(), 0.0;
  return m;
}

Eigen::Vector3d Vee(const Eigen::Matrix3d& m) { return {m(2, 1), m(0, 2), m(1, 0)}; }

Eigen::Quaterniond Exp(const Eigen::Vector3d& rotation_vector) {
  const double theta = rotation_vector.norm();
  if (theta < kSmallAngle) {
    const Eigen::Vector3d half = 0.5 * rotation_vector;
    return Eigen::Quaterniond(1.0 - theta * theta / 8.0, half.x(), half.y(), half.z())
        .normalized();
  }
  const Eigen::Vector3d axis_sin = std::sin(0.5 * theta) / theta * rotation_vector;
  return Eigen::Quaterniond(std::cos(0.5 * theta), axis_sin.x(), axis_sin.y(), axis_sin.z());
}

Eigen::Vector3d Log(const Eigen::Quaterniond& q_in) {
  // q and -q are the same rotation; the one with w >= 0 gives the angle in [0, pi].
  const Eigen::Quaterniond q = q_in.w() < 0.0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const Eigen::Vector3d v = q.vec();
  const double sin_half = v.norm();
  if (sin_half < kSmallAngle) {
    return 2.0 / q.w() * v;
  }
  const double theta = 2.0 * std::atan2(sin_half, q.w());
  return theta / sin_half * v;
}

Eigen::Quaterniond BoxPlus(const Eigen::Quaterniond& q, const Eigen::Vector3d& delta) {
  return (q * Exp(delta)).normalized();
}

Eigen::Vector3d BoxMinus(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q0) {
  return Log(q0.conjugate() * q1);
}

Eigen::Matrix3d RightJacobian(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d K = Hat(phi);
  if (theta < kSmallAngle) {
    return Eigen::Matrix3d::Identity() - 0.5 * K + K * K / 6.0;
  }
  const double t2 = theta * theta;
  return Eigen::Matrix3d::Identity() - (1.0 - std::cos(theta)) / t2 * K +
         (theta - std::sin(theta)) / (t2 * theta) * K * K;
}

Eigen::Matrix3d RightJacobianInverse(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d K = Hat(phi);
  if (theta < kSmallAngle) {
    return Eigen::Matrix3d::Identity() + 0.5 * K + K * K / 12.0;
  }
  const double t2 = theta * theta;
  const double c = 1.0 / t2 - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Eigen::Matrix3d::Identity() + 0.5 * K + c * K * K;
}

Eigen::Matrix3d LeftJacobian(const Eigen::Vector3d& phi) { return RightJacobian(-phi); }

BoxMinusJacobians BoxMinusJacobian(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q0) {
  const Eigen::Vector3d delta = BoxMinus(q1, q0);
  // Log(Exp(delta) Exp(e)) = delta + JrInv(delta) e, and
  // Log(Exp(-e) Exp(delta)) = delta - JlInv(delta) e with JlInv(delta) = JrInv(-delta).
  return {RightJacobianInverse(delta), -RightJacobianInverse(-delta)};
}

Eigen::Matrix3d BoxPlusJacobianDelta(const Eigen::Vector3d& delta) { return RightJacobian(delta); }

Eigen::Matrix3d BoxPlusJacobianQ(const Eigen::Vector3d& delta) {
  return Exp(delta).toRotationMatrix().transpose();
}

Eigen::Quaterniond FromRollPitchYaw(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

Eigen::Vector3d ToRollPitchYaw(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

}  // namespace dve::so3
