#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/core/measurements.h"
#include "estimator/core/time.h"
#include "sim/random/random_stream.h"
#include "sim/scenario/imu_config.h"
#include "sim/sensors/bias_instability.h"

/// Strapdown IMU model (Kalibr continuous-time noise model) and the rigid-body kinematics that
/// carry the body's truth to the IMU site.
namespace dve {

/// Standard gravity of the world [m/s^2] (README: W is z up, gravity (0, 0, -9.81)).
inline Eigen::Vector3d StandardGravity_W() { return {0.0, 0.0, -9.81}; }

/// Rigid-body truth of the body frame B at one instant.
struct BodyTruth {
  TimeNs t = 0;                                            ///< time [ns]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< orientation of B in W
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();        ///< angular velocity, in B [rad/s]
  Eigen::Vector3d dw_WB_B = Eigen::Vector3d::Zero();       ///< angular acceleration, in B [rad/s^2]
  Eigen::Vector3d a_WB_W = Eigen::Vector3d::Zero();        ///< acceleration of B's origin, in W [m/s^2]
  Eigen::Vector3d g_W = StandardGravity_W();               ///< gravity, in W [m/s^2]
};

/// Truth at the IMU site: what an ideal IMU there would sense.
struct ImuSiteTruth {
  TimeNs t = 0;                                            ///< time [ns]
  Eigen::Quaterniond q_WI = Eigen::Quaterniond::Identity();  ///< orientation of I in W
  Eigen::Vector3d w_WI_I = Eigen::Vector3d::Zero();        ///< angular velocity, in I [rad/s]
  Eigen::Vector3d a_WI_W = Eigen::Vector3d::Zero();        ///< acceleration of the site, in W [m/s^2]
  Eigen::Vector3d g_W = StandardGravity_W();               ///< gravity, in W [m/s^2]

  /// Ideal specific force, in I [m/s^2]: R_WI^T (a_WI_W - g_W); (0, 0, +9.81) at rest and level.
  Eigen::Vector3d SpecificForce_I() const { return q_WI.conjugate() * (a_WI_W - g_W); }
};

/// Carries body truth to an IMU at p_BI [m, in B] with orientation q_BI (the plant does the
/// same for the vehicle model's "imu" site; this is for truth from elsewhere):
/// a_WI_W = a_WB_W + R_WB (dw x p_BI + w x (w x p_BI)), w_WI_I = R_BI^T w_WB_B.
ImuSiteTruth ImuSiteFromBody(const BodyTruth& body, const Eigen::Vector3d& p_BI,
                             const Eigen::Quaterniond& q_BI);

/// One simulated IMU sample with the errors that were in it, for evaluation.
struct ImuReading {
  ImuSample sample;                                       ///< what the estimator receives
  Eigen::Vector3d gyro_bias_I = Eigen::Vector3d::Zero();  ///< true gyro bias in the sample [rad/s]
  Eigen::Vector3d accel_bias_I = Eigen::Vector3d::Zero(); ///< true accel bias in the sample [m/s^2]
};

/// The IMU of one run. Per axis, at sample k with dt = 1 / rate_hz:
///   gyro  = M_g w + b_g[k] + c_g[k] + sigma_g / sqrt(dt) n,  b_g[k] = b_g[k-1] + sigma_bg sqrt(dt) n'
///   accel = M_a f + b_a[k] + c_a[k] + sigma_a / sqrt(dt) n,  b_a[k] = b_a[k-1] + sigma_ba sqrt(dt) n'
/// with M = I + diag(scale errors) + off-diagonal misalignment, b[0] the turn-on bias and c the
/// bias instability (flicker, BiasInstability). The turn-on errors are drawn at construction
/// (always, so enabling one does not shift the noise that follows); each sample then draws 6
/// bias increments and 6 white-noise values. The flicker draws from its own stream, derived
/// from this one's seed ("bias_instability"), so turning it on or off leaves the rest of the
/// noise as it was. The output sequence is a pure function of (truth sequence, config, rate,
/// stream). The recorded biases include the flicker.
class ImuModel {
 public:
  /// Throws ConfigError when `config` is invalid or rate_hz is not positive.
  ImuModel(const ImuConfig& config, double rate_hz, RandomStream stream);

  /// The sample for the truth at the IMU site; call once per IMU tick, in time order.
  ImuReading Sample(const ImuSiteTruth& truth);

  const Eigen::Matrix3d& gyro_error_matrix() const { return gyro_matrix_; }
  const Eigen::Matrix3d& accel_error_matrix() const { return accel_matrix_; }

 private:
  Eigen::Vector3d NormalVector();

  ImuConfig config_;
  double dt_s_;
  RandomStream stream_;
  Eigen::Matrix3d gyro_matrix_;
  Eigen::Matrix3d accel_matrix_;
  Eigen::Vector3d gyro_bias_;
  Eigen::Vector3d accel_bias_;
  BiasInstability gyro_flicker_;
  BiasInstability accel_flicker_;
  bool first_sample_ = true;
};

}  // namespace dve
