#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "estimator/core/estimate.h"
#include "estimator/core/measurements.h"
#include "estimator/core/so3.h"
#include "estimator/features/feature.h"
#include "sim/random/random_stream.h"

/// A synthetic visual-inertial scenario without rendering, for estimator tests:
///  - an analytic trajectory of the IMU frame I (a loop with height, roll, pitch and yaw
///    oscillations) with exact rate, velocity and acceleration;
///  - IMU samples from it with the Kalibr noise model (white noise sigma_c / sqrt(dt), bias
///    random walk sigma_b sqrt(dt)), drawn from named RandomStreams;
///  - a landmark map on the wall of a cylindrical room, each landmark with its own fixed random
///    descriptor, score and modality, projected into the camera with pixel noise, and with
///    D435-like depth (sigma_z = z^2 s / (f B)).
/// Frames: W world z up, I IMU (B = I here), C camera optical. Link dve_random and dve_core.
namespace dve::testing {

/// The truth of I at one instant.
struct TruthPoint {
  Eigen::Vector3d p_WI = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Matrix3d R_WI = Eigen::Matrix3d::Identity();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();   ///< velocity of I in W [m/s]
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();   ///< acceleration of I in W [m/s^2]
  Eigen::Vector3d w_I = Eigen::Vector3d::Zero();   ///< angular velocity of I in W, in I [rad/s]
};

/// p(t) = (r cos(W t), r sin(W t), h + A sin(2 W t)), W = 2 pi / period; yaw turns once per
/// loop (looking half-way between the direction of travel and the wall), with small roll,
/// pitch and yaw oscillations for excitation. All derivatives analytic.
struct LoopTrajectory {
  double radius_m = 2.5;
  double period_s = 60.0;
  double height_m = 1.0;
  double height_amplitude_m = 0.3;
  double roll_amplitude = 0.08;   ///< [rad]
  double pitch_amplitude = 0.08;  ///< [rad]
  double yaw_amplitude = 0.15;    ///< [rad]

  TruthPoint At(double t) const {
    const double W = 2.0 * M_PI / period_s;
    const double c = std::cos(W * t), s = std::sin(W * t);
    const double c2 = std::cos(2 * W * t), s2 = std::sin(2 * W * t);
    TruthPoint out;
    out.p_WI = {radius_m * c, radius_m * s, height_m + height_amplitude_m * s2};
    out.v_W = {-radius_m * W * s, radius_m * W * c, 2 * W * height_amplitude_m * c2};
    out.a_W = {-radius_m * W * W * c, -radius_m * W * W * s,
               -4 * W * W * height_amplitude_m * s2};
    // Angles and their rates: phi = A sin(k t + c0) -> phi' = A k cos(k t + c0).
    const double kr = 2 * M_PI / 7.0, kp = 2 * M_PI / 5.0, ky = 2 * M_PI / 9.0;
    const double phi = roll_amplitude * std::sin(kr * t);
    const double dphi = roll_amplitude * kr * std::cos(kr * t);
    const double theta = pitch_amplitude * std::sin(kp * t + 1.0);
    const double dtheta = pitch_amplitude * kp * std::cos(kp * t + 1.0);
    const double psi = W * t + M_PI / 4.0 + yaw_amplitude * std::sin(ky * t);
    const double dpsi = W + yaw_amplitude * ky * std::cos(ky * t);
    out.R_WI = so3::FromRollPitchYaw(phi, theta, psi).toRotationMatrix();
    // Body rates of R = Rz(psi) Ry(theta) Rx(phi).
    const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta),
                 st = std::sin(theta);
    out.w_I = {dphi - dpsi * st, dtheta * cf + dpsi * sf * ct, dpsi * cf * ct - dtheta * sf};
    return out;
  }
};

struct Landmark {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Descriptor256 descriptor;
  double score = 0.0;
  FeatureModality modality = FeatureModality::kVisual;
};

/// `count` landmarks uniformly on the wall of a cylinder of radius `radius_m` about the z axis,
/// between z_min_m and z_max_m.
inline std::vector<Landmark> MakeCylinderRoom(std::uint64_t seed, int count, double radius_m,
                                              double z_min_m, double z_max_m) {
  RandomStream random(seed, "synthetic_vio/landmarks");
  std::vector<Landmark> map(count);
  for (Landmark& l : map) {
    const double angle = random.Uniform(-M_PI, M_PI);
    l.p_W = {radius_m * std::cos(angle), radius_m * std::sin(angle),
             random.Uniform(z_min_m, z_max_m)};
    for (int w = 0; w < 4; ++w) {
      const std::uint64_t bits = random.NextU64();
      for (int b = 0; b < 64; ++b) l.descriptor[64 * w + b] = ((bits >> b) & 1u) != 0;
    }
    l.score = random.Uniform01();
    l.modality = static_cast<FeatureModality>(random.NextU64() % 3);
  }
  return map;
}

struct SyntheticVioConfig {
  double imu_rate_hz = 200.0;
  double camera_rate_hz = 10.0;
  double gyro_noise_density = 6.11e-5;     ///< [rad/s/sqrt(Hz)]
  double gyro_bias_random_walk = 4.0e-6;   ///< [rad/s^2/sqrt(Hz)]
  double accel_noise_density = 1.37e-3;    ///< [m/s^2/sqrt(Hz)]
  double accel_bias_random_walk = 5.0e-5;  ///< [m/s^3/sqrt(Hz)]
  double gravity = 9.81;
  Eigen::Vector3d initial_gyro_bias = Eigen::Vector3d::Zero();   ///< [rad/s]
  Eigen::Vector3d initial_accel_bias = Eigen::Vector3d::Zero();  ///< [m/s^2]
  double pixel_noise_px = 1.0;
  double depth_subpixel_px = 0.08;
  double depth_baseline_m = 0.05;
  double min_depth_m = 0.2;
  double max_depth_m = 6.0;       ///< beyond, depth is reported as 0 (missing)
  int max_detections = 150;       ///< the best-scored visible landmarks are reported
  CameraIntrinsics intrinsics;
  Eigen::Matrix3d R_IC = so3::FromRollPitchYaw(-M_PI / 2, 0.0, -M_PI / 2).toRotationMatrix();
  Eigen::Vector3d p_IC = Eigen::Vector3d(0.08, 0.0, 0.03);  ///< [m]
};

/// Generates the sensor streams of one seeded run along a trajectory.
template <class Trajectory>
class SyntheticVio {
 public:
  SyntheticVio(const SyntheticVioConfig& config, Trajectory trajectory,
               std::vector<Landmark> map, std::uint64_t seed)
      : config_(config),
        trajectory_(trajectory),
        map_(std::move(map)),
        imu_noise_(seed, "synthetic_vio/imu_noise"),
        imu_bias_(seed, "synthetic_vio/imu_bias"),
        pixel_noise_(seed, "synthetic_vio/pixel_noise"),
        depth_noise_(seed, "synthetic_vio/depth_noise"),
        gyro_bias_(config.initial_gyro_bias),
        accel_bias_(config.initial_accel_bias) {}

  TimeNs imu_period_ns() const { return PeriodNs(config_.imu_rate_hz); }
  TimeNs camera_period_ns() const { return PeriodNs(config_.camera_rate_hz); }
  const Trajectory& trajectory() const { return trajectory_; }
  const SyntheticVioConfig& config() const { return config_; }
  /// True biases at the latest IMU sample.
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }

  /// The next IMU sample (k = 0, 1, ... at t = k / imu_rate).
  ImuSample NextImu() {
    const TimeNs t = imu_index_ * imu_period_ns();
    const double dt = ToSeconds(imu_period_ns());
    if (imu_index_ > 0) {
      for (int k = 0; k < 3; ++k) {
        gyro_bias_[k] += config_.gyro_bias_random_walk * std::sqrt(dt) * imu_bias_.Normal();
        accel_bias_[k] += config_.accel_bias_random_walk * std::sqrt(dt) * imu_bias_.Normal();
      }
    }
    const TruthPoint truth = trajectory_.At(ToSeconds(t));
    const Eigen::Vector3d g_W(0.0, 0.0, -config_.gravity);
    ImuSample sample;
    sample.t = t;
    sample.w_WI_I = truth.w_I + gyro_bias_;
    sample.f_I = truth.R_WI.transpose() * (truth.a_W - g_W) + accel_bias_;
    for (int k = 0; k < 3; ++k) {
      sample.w_WI_I[k] += config_.gyro_noise_density / std::sqrt(dt) * imu_noise_.Normal();
      sample.f_I[k] += config_.accel_noise_density / std::sqrt(dt) * imu_noise_.Normal();
    }
    ++imu_index_;
    return sample;
  }

  /// The detections of a frame at time t: visible landmarks, best score first, with noise.
  FeatureList Features(TimeNs t) {
    const TruthPoint truth = trajectory_.At(ToSeconds(t));
    const Eigen::Matrix3d R_WC = truth.R_WI * config_.R_IC;
    const Eigen::Vector3d p_WC = truth.p_WI + truth.R_WI * config_.p_IC;
    const CameraIntrinsics& k = config_.intrinsics;
    std::vector<std::pair<double, int>> visible;
    for (int i = 0; i < static_cast<int>(map_.size()); ++i) {
      const Eigen::Vector3d p_C = R_WC.transpose() * (map_[i].p_W - p_WC);
      if (p_C.z() < config_.min_depth_m) continue;
      const Eigen::Vector2d uv = k.Project(p_C);
      if (uv.x() < 0 || uv.y() < 0 || uv.x() > k.width_px - 1 || uv.y() > k.height_px - 1) {
        continue;
      }
      visible.push_back({-map_[i].score, i});
    }
    std::sort(visible.begin(), visible.end());
    if (static_cast<int>(visible.size()) > config_.max_detections) {
      visible.resize(config_.max_detections);
    }
    FeatureList out;
    for (const auto& [neg_score, i] : visible) {
      const Eigen::Vector3d p_C = R_WC.transpose() * (map_[i].p_W - p_WC);
      Feature f;
      f.uv_px = k.Project(p_C);
      f.uv_px.x() += config_.pixel_noise_px * pixel_noise_.Normal();
      f.uv_px.y() += config_.pixel_noise_px * pixel_noise_.Normal();
      f.score = -neg_score;
      f.modality = map_[i].modality;
      f.descriptor = map_[i].descriptor;
      const double z = p_C.z();
      const double sigma_z =
          z * z * config_.depth_subpixel_px / (k.fx * config_.depth_baseline_m);
      const double noisy_z = z + sigma_z * depth_noise_.Normal();
      f.depth_m = z <= config_.max_depth_m ? noisy_z : 0.0;
      out.push_back(f);
    }
    return out;
  }

 private:
  SyntheticVioConfig config_;
  Trajectory trajectory_;
  std::vector<Landmark> map_;
  RandomStream imu_noise_, imu_bias_, pixel_noise_, depth_noise_;
  Eigen::Vector3d gyro_bias_, accel_bias_;
  std::int64_t imu_index_ = 0;
};

/// The true state of I (= B) at time t as a StateEstimate (biases from the generator).
template <class Trajectory>
StateEstimate TruthEstimate(const Trajectory& trajectory, TimeNs t,
                            const Eigen::Vector3d& gyro_bias, const Eigen::Vector3d& accel_bias) {
  const TruthPoint truth = trajectory.At(ToSeconds(t));
  StateEstimate s;
  s.t = t;
  s.status = EstimatorStatus::kTracking;
  s.p_WB = truth.p_WI;
  s.q_WB = Eigen::Quaterniond(truth.R_WI).normalized();
  s.v_WB_W = truth.v_W;
  s.gyro_bias_I = gyro_bias;
  s.accel_bias_I = accel_bias;
  return s;
}

/// Moves a state by a draw from N(0, diag(sigmas^2)) in the error-state order of estimate.h
/// (sigmas: 15 entries), and sets that diagonal as its covariance.
inline StateEstimate PerturbedStart(const StateEstimate& truth,
                                    const Eigen::Matrix<double, kNavErrorDim, 1>& sigmas,
                                    RandomStream& random) {
  Eigen::Matrix<double, kNavErrorDim, 1> d;
  for (int i = 0; i < kNavErrorDim; ++i) d[i] = sigmas[i] * random.Normal();
  StateEstimate s = truth;
  using I = NavErrorIndex;
  s.p_WB += d.segment<3>(I::kPosition);
  s.q_WB = so3::BoxPlus(truth.q_WB, d.segment<3>(I::kAttitude));
  s.v_WB_W += d.segment<3>(I::kVelocity);
  s.gyro_bias_I += d.segment<3>(I::kGyroBias);
  s.accel_bias_I += d.segment<3>(I::kAccelBias);
  s.covariance = sigmas.cwiseAbs2().asDiagonal();
  return s;
}

/// Position and orientation errors of an estimate against the truth (e_p = p - p_hat in W;
/// e_R = Log(R_hat^T R), a right perturbation in B like the covariance) and their NEES.
struct PoseError {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d orientation = Eigen::Vector3d::Zero();
  double nees_position = 0.0;
  double nees_orientation = 0.0;
};
inline PoseError ComputePoseError(const StateEstimate& estimate, const Eigen::Vector3d& p_WB,
                                  const Eigen::Matrix3d& R_WB) {
  PoseError e;
  using I = NavErrorIndex;
  e.position = p_WB - estimate.p_WB;
  e.orientation = so3::BoxMinus(Eigen::Quaterniond(R_WB), estimate.q_WB);
  const Eigen::Matrix3d P_p = estimate.covariance.block<3, 3>(I::kPosition, I::kPosition);
  const Eigen::Matrix3d P_r = estimate.covariance.block<3, 3>(I::kAttitude, I::kAttitude);
  e.nees_position = e.position.dot(P_p.ldlt().solve(e.position));
  e.nees_orientation = e.orientation.dot(P_r.ldlt().solve(e.orientation));
  return e;
}

}  // namespace dve::testing
