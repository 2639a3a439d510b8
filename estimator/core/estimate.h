#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/core/time.h"

/// What the estimator produces.
///
/// Frames: W = world (z up, gravity (0, 0, -9.81) m/s^2); B = vehicle body (x forward, y left,
/// z up); I = IMU frame.
namespace dve {

/// Health of an estimator, reported with every estimate.
enum class EstimatorStatus {
  kUninitialized,  ///< no estimate yet (waiting for a static period or a prior)
  kTracking,       ///< estimate valid
  kDiverged,       ///< estimate no longer trustworthy (non-finite, covariance not PD, ...)
};

/// Size of the navigation error state: position, attitude, velocity, gyro bias, accel bias.
inline constexpr int kNavErrorDim = 15;

/// Indices of the blocks of the navigation error state (3 each), in the order of `covariance`.
struct NavErrorIndex {
  static constexpr int kPosition = 0;   ///< d p_WB in W [m]
  static constexpr int kAttitude = 3;   ///< d theta, right perturbation of R_WB, in B [rad]
  static constexpr int kVelocity = 6;   ///< d v_WB_W in W [m/s]
  static constexpr int kGyroBias = 9;   ///< d b_g in I [rad/s]
  static constexpr int kAccelBias = 12; ///< d b_a in I [m/s^2]
};

/// A navigation estimate of the body in the world frame.
struct StateEstimate {
  TimeNs t = 0;                                           ///< time of validity [ns]
  EstimatorStatus status = EstimatorStatus::kUninitialized;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();         ///< position of B in W [m]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< attitude of B in W (Hamilton)
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();       ///< velocity of B in W, in W [m/s]
  Eigen::Vector3d gyro_bias_I = Eigen::Vector3d::Zero();  ///< gyroscope bias in I [rad/s]
  Eigen::Vector3d accel_bias_I = Eigen::Vector3d::Zero(); ///< accelerometer bias in I [m/s^2]
  /// Error-state covariance, blocks ordered as in NavErrorIndex [SI units squared].
  Eigen::Matrix<double, kNavErrorDim, kNavErrorDim> covariance =
      Eigen::Matrix<double, kNavErrorDim, kNavErrorDim>::Identity();
};

}  // namespace dve
