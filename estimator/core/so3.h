#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

/// Rotation helpers on SO(3) with Hamilton unit quaternions (Eigen's convention).
///
/// Perturbations are on the right, in the body frame: for R_WB,
///   BoxPlus(q_WB, d) = q_WB * Exp(d)      and      BoxMinus(q1, q0) = Log(q0^-1 * q1),
/// so that BoxMinus(BoxPlus(q, d), q) = d for |d| < pi. Rotation vectors are in radians.
namespace dve::so3 {

/// Skew-symmetric matrix with Hat(a) * b = a x b.
Eigen::Matrix3d Hat(const Eigen::Vector3d& a);

/// Inverse of Hat for a skew-symmetric matrix.
Eigen::Vector3d Vee(const Eigen::Matrix3d& m);

/// Exponential map: rotation vector [rad] to unit quaternion.
Eigen::Quaterniond Exp(const Eigen::Vector3d& rotation_vector);

/// Logarithm map: unit quaternion to rotation vector [rad] with norm in [0, pi].
Eigen::Vector3d Log(const Eigen::Quaterniond& q);

/// Right-perturbation update q * Exp(delta).
Eigen::Quaterniond BoxPlus(const Eigen::Quaterniond& q, const Eigen::Vector3d& delta);

/// The rotation vector delta with q1 = q0 * Exp(delta).
Eigen::Vector3d BoxMinus(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q0);

/// Right Jacobian Jr(phi): Exp(phi + d) ~= Exp(phi) * Exp(Jr(phi) d) for small d.
Eigen::Matrix3d RightJacobian(const Eigen::Vector3d& phi);

/// Inverse of the right Jacobian: Log(Exp(phi) * Exp(d)) ~= phi + JrInv(phi) d.
Eigen::Matrix3d RightJacobianInverse(const Eigen::Vector3d& phi);

/// Left Jacobian Jl(phi) = Jr(-phi): Exp(phi + d) ~= Exp(Jl(phi) d) * Exp(phi).
Eigen::Matrix3d LeftJacobian(const Eigen::Vector3d& phi);

/// Jacobians of BoxPlus and BoxMinus with respect to their tangent-space arguments.
/// d BoxMinus(BoxPlus(q, delta), q) / d delta at delta = 0 is the identity; these give the
/// general case used when chaining errors through a filter update.
struct BoxMinusJacobians {
  Eigen::Matrix3d d_q1;  ///< d BoxMinus(q1 * Exp(e), q0) / d e at e = 0
  Eigen::Matrix3d d_q0;  ///< d BoxMinus(q1, q0 * Exp(e)) / d e at e = 0
};
BoxMinusJacobians BoxMinusJacobian(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q0);

/// d BoxPlus(q, delta) / d delta, as a right perturbation of the result: Jr(delta).
Eigen::Matrix3d BoxPlusJacobianDelta(const Eigen::Vector3d& delta);

/// d BoxPlus(q * Exp(e), delta) / d e at e = 0, as a right perturbation of the result:
/// Exp(delta)^T.
Eigen::Matrix3d BoxPlusJacobianQ(const Eigen::Vector3d& delta);

/// Roll, pitch, yaw [rad] (intrinsic z-y'-x'', R = Rz(yaw) Ry(pitch) Rx(roll)) to quaternion.
Eigen::Quaterniond FromRollPitchYaw(double roll, double pitch, double yaw);

/// Quaternion to roll, pitch, yaw [rad], the inverse of FromRollPitchYaw away from pitch = +-pi/2.
Eigen::Vector3d ToRollPitchYaw(const Eigen::Quaterniond& q);

}  // namespace dve::so3
