#pragma once

#include <Eigen/Core>

#include "estimator/core/measurements.h"

/// The 2-DoF bearing of a robot-centric feature (paper: "azimuth and elevation angles").
///
/// A feature of the state is (alpha, beta, rho) in the camera frame C (x right, y down,
/// z forward): azimuth alpha about C's y axis from the optical axis, elevation beta towards +y,
///   mu(alpha, beta) = (sin(alpha) cos(beta), sin(beta), cos(alpha) cos(beta)),
/// and inverse distance rho = 1 / |p_CF| along mu (not the planar depth). The angles are a plain
/// 2-vector (no manifold), singular only at beta = +-pi/2, 90 degrees off the optical axis,
/// where no visible feature lies; pixels depend on the bearing alone.
namespace dve::filter {

/// Unit bearing mu(alpha, beta) in C.
Eigen::Vector3d BearingVector(double alpha, double beta);

/// (alpha, beta) [rad] of a direction in C (need not be unit length; z > 0 expected).
Eigen::Vector2d BearingAngles(const Eigen::Vector3d& direction_C);

/// A pixel predicted from a bearing and its Jacobian d(u, v) / d(alpha, beta) [px/rad].
struct PixelPrediction {
  bool valid = false;  ///< false when the bearing points behind the camera
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();
  Eigen::Matrix2d d_bearing = Eigen::Matrix2d::Zero();
};
PixelPrediction ProjectBearing(const CameraIntrinsics& intrinsics, double alpha, double beta);

/// The bearing (alpha, beta) of a pixel and its Jacobian d(alpha, beta) / d(u, v) [rad/px].
struct BearingFromPixel {
  Eigen::Vector2d angles = Eigen::Vector2d::Zero();
  Eigen::Matrix2d d_pixel = Eigen::Matrix2d::Zero();
};
BearingFromPixel UnprojectPixel(const CameraIntrinsics& intrinsics, const Eigen::Vector2d& uv_px);

/// Time derivative of a feature (alpha, beta, rho) seen from a camera moving with velocity v_C
/// [m/s] and angular velocity w_C [rad/s] (both of C relative to W, expressed in C), for a
/// landmark fixed in W: p_CF' = -w_C x p_CF - v_C. Jacobians with respect to the feature, v_C
/// and w_C come with it.
struct FeatureRate {
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();       ///< (alpha', beta', rho')
  Eigen::Matrix3d d_feature = Eigen::Matrix3d::Zero();  ///< d rate / d (alpha, beta, rho)
  Eigen::Matrix3d d_v_C = Eigen::Matrix3d::Zero();      ///< d rate / d v_C
  Eigen::Matrix3d d_w_C = Eigen::Matrix3d::Zero();      ///< d rate / d w_C
};
FeatureRate FeatureDynamics(const Eigen::Vector3d& feature, const Eigen::Vector3d& v_C,
                            const Eigen::Vector3d& w_C);

}  // namespace dve::filter
