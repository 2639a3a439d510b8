#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/core/time.h"

namespace dve {

/// Ground truth of the vehicle at one instant, from the plant.
/// Frames: W world (z up, gravity (0, 0, -9.81) m/s^2), B body (x forward, y left, z up, origin
/// at the centre of mass), I IMU (the "imu" site of the vehicle model, rigid on B).
struct TruthState {
  TimeNs t = 0;  ///< time [ns], tick * physics period

  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();             ///< position of B in W [m]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();   ///< attitude of B in W (Hamilton)
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();           ///< velocity of B, in W [m/s]
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();           ///< angular velocity, in B [rad/s]
  Eigen::Vector3d a_WB_W = Eigen::Vector3d::Zero();           ///< acceleration of B, in W [m/s^2]
  Eigen::Vector3d alpha_WB_B = Eigen::Vector3d::Zero();       ///< angular accel., in B [rad/s^2]

  Eigen::Vector3d p_WI = Eigen::Vector3d::Zero();             ///< position of I in W [m]
  Eigen::Quaterniond q_WI = Eigen::Quaterniond::Identity();   ///< attitude of I in W
  Eigen::Vector3d v_WI_W = Eigen::Vector3d::Zero();           ///< velocity of I, in W [m/s]
  Eigen::Vector3d w_WI_I = Eigen::Vector3d::Zero();           ///< angular velocity, in I [rad/s]
  Eigen::Vector3d a_WI_W = Eigen::Vector3d::Zero();           ///< acceleration of I, in W [m/s^2]
  /// Specific force at I, in I [m/s^2]: R_IW (a_WI_W - g_W); reads (0, 0, +9.81) level at rest.
  /// This is what an ideal accelerometer at the IMU site measures.
  Eigen::Vector3d f_I = Eigen::Vector3d::Zero();

  Eigen::Isometry3d X_WB() const { return Pose(p_WB, q_WB); }  ///< pose of B in W
  Eigen::Isometry3d X_WI() const { return Pose(p_WI, q_WI); }  ///< pose of I in W

 private:
  static Eigen::Isometry3d Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = q.toRotationMatrix();
    X.translation() = p;
    return X;
  }
};

/// A prescribed motion of the body, for kinematic (hand-held) runs: the plant places the
/// vehicle there instead of integrating forces. Same frames and units as TruthState.
struct KinematicState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_WB_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha_WB_B = Eigen::Vector3d::Zero();
};

}  // namespace dve
