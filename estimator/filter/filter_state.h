#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "estimator/features/feature.h"

/// The state of the robot-centric EKF.
///
/// Nominal state: the IMU frame I in the world W (position p_WI, attitude q_WI), the velocity
/// of I in W expressed in I (robot-centric, as in ROVIO), the gyro and accel biases in I, and up
/// to `max_features` robot-centric features (alpha, beta, rho) in the camera frame C
/// (estimator/filter/bearing.h).
///
/// Error state, in this order (the first 15 as in estimator/core/estimate.h, but with the
/// velocity in I):
///   [0, 3)   d p_WI in W [m]
///   [3, 6)   d theta_WI, right perturbation q_WI * Exp(d theta), in I [rad]
///   [6, 9)   d v_I [m/s]
///   [9, 12)  d b_g [rad/s]
///   [12, 15) d b_a [m/s^2]
///   15 + 3 i + (0, 1, 2): d alpha, d beta [rad], d rho [1/m] of feature slot i.
/// Rows and columns of inactive slots are kept at zero.
namespace dve::filter {

inline constexpr int kNavDim = 15;
inline constexpr int kPos = 0;
inline constexpr int kAtt = 3;
inline constexpr int kVel = 6;
inline constexpr int kBg = 9;
inline constexpr int kBa = 12;

/// Index of the first error-state entry of feature slot `slot`.
inline constexpr int FeatureIndex(int slot) { return kNavDim + 3 * slot; }

struct NavState {
  Eigen::Vector3d p_WI = Eigen::Vector3d::Zero();             ///< position of I in W [m]
  Eigen::Quaterniond q_WI = Eigen::Quaterniond::Identity();    ///< attitude of I in W
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();  ///< velocity of I in W, expressed in I [m/s]
  Eigen::Vector3d b_g = Eigen::Vector3d::Zero();  ///< gyro bias in I [rad/s]
  Eigen::Vector3d b_a = Eigen::Vector3d::Zero();  ///< accel bias in I [m/s^2]
};

/// One landmark slot of the state.
struct FeatureSlot {
  bool active = false;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  ///< (alpha [rad], beta [rad], rho [1/m]) in C
  Descriptor256 descriptor;                     ///< descriptor of the last used observation
  double descriptor_angle_rad = 0.0;            ///< its orientation, image axes [rad]
  DepthTemplate depth_template{};               ///< depth shape of that observation [m]
  FeatureModality modality = FeatureModality::kVisual;  ///< modality at initialisation
  bool depth_initialised = false;  ///< rho came from a depth measurement, not the prior
  int misses = 0;                  ///< frames in a row without a used match
  int age_frames = 0;              ///< camera frames since initialisation (0 in that frame)
  std::int64_t id = -1;            ///< unique over the run, for logs
};

struct FilterState {
  NavState nav;
  std::vector<FeatureSlot> slots;
  Eigen::MatrixXd covariance;  ///< error-state covariance, (15 + 3 slots)^2 [SI units^2]

  explicit FilterState(int max_features = 25)
      : slots(max_features),
        covariance(Eigen::MatrixXd::Zero(FeatureIndex(max_features), FeatureIndex(max_features))) {}

  int max_features() const { return static_cast<int>(slots.size()); }
  int ActiveCount() const {
    int n = 0;
    for (const FeatureSlot& s : slots) n += s.active ? 1 : 0;
    return n;
  }
};

/// The camera mount: R_IC and p_IC (position of C in I [m]).
struct CameraMount {
  Eigen::Matrix3d R_IC = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_IC = Eigen::Vector3d::Zero();
};

}  // namespace dve::filter
