#include "estimator/estimator.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "estimator/core/so3.h"
#include "estimator/filter/bearing.h"

namespace dve {
namespace {

using filter::kAtt;
using filter::kBa;
using filter::kBg;
using filter::kPos;
using filter::kVel;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using NavMatrix = Eigen::Matrix<double, kNavErrorDim, kNavErrorDim>;

constexpr double kDegToRad = M_PI / 180.0;

}  // namespace

BodyEstimate BodyFromImu(const filter::NavState& nav, const Matrix3d& R_IB, const Vector3d& p_IB,
                         const Vector3d& w_m) {
  // p_WB = p_WI + R p_IB,  R_WB = R R_IB,  v_WB_W = R (v_I + w x p_IB) with w = w_m - b_g.
  const Matrix3d R = nav.q_WI.toRotationMatrix();
  const Vector3d w = w_m - nav.b_g;
  const Vector3d v_point_I = nav.v_I + w.cross(p_IB);
  BodyEstimate out;
  out.p_WB = nav.p_WI + R * p_IB;
  out.q_WB = Eigen::Quaterniond(R * R_IB).normalized();
  out.v_WB_W = R * v_point_I;
  NavMatrix& J = out.d_nav;
  J.setZero();
  using I = NavErrorIndex;
  J.block<3, 3>(I::kPosition, kPos) = Matrix3d::Identity();
  J.block<3, 3>(I::kPosition, kAtt) = -R * so3::Hat(p_IB);
  // R Exp(d) R_IB = R_WB Exp(R_IB^T d).
  J.block<3, 3>(I::kAttitude, kAtt) = R_IB.transpose();
  J.block<3, 3>(I::kVelocity, kAtt) = -R * so3::Hat(v_point_I);
  J.block<3, 3>(I::kVelocity, kVel) = R;
  J.block<3, 3>(I::kVelocity, kBg) = R * so3::Hat(p_IB);
  J.block<3, 3>(I::kGyroBias, kBg) = Matrix3d::Identity();
  J.block<3, 3>(I::kAccelBias, kBa) = Matrix3d::Identity();
  return out;
}

Estimator::Estimator(const FilterConfig& config, std::unique_ptr<FrontEnd> front_end)
    : config_(config), front_end_(std::move(front_end)), ekf_(config) {
  const Vector3d rpy = config.extrinsics.rpy_IB_deg * kDegToRad;
  R_IB_ = so3::FromRollPitchYaw(rpy[0], rpy[1], rpy[2]).toRotationMatrix();
  p_IB_ = config.extrinsics.p_IB_m;
}

void Estimator::InitializeFromState(const StateEstimate& state) {
  const Vector3d w_m = has_last_imu_ ? last_imu_.w_WI_I : Vector3d(state.gyro_bias_I);
  filter::NavState nav;
  const Matrix3d R_WB = state.q_WB.toRotationMatrix();
  const Matrix3d R_WI = R_WB * R_IB_.transpose();
  nav.q_WI = Eigen::Quaterniond(R_WI).normalized();
  nav.p_WI = state.p_WB - R_WI * p_IB_;
  nav.b_g = state.gyro_bias_I;
  nav.b_a = state.accel_bias_I;
  nav.v_I = R_WI.transpose() * state.v_WB_W - (w_m - nav.b_g).cross(p_IB_);
  const NavMatrix J = BodyFromImu(nav, R_IB_, p_IB_, w_m).d_nav;
  const NavMatrix J_inv = J.inverse();
  ekf_.Initialize(nav, J_inv * state.covariance * J_inv.transpose());
  t_ = state.t;
  static_window_.clear();
}

void Estimator::PropagateTo(TimeNs t, const Vector3d& w_m, const Vector3d& f_m) {
  if (t <= t_) return;
  filter::ImuInterval interval;
  interval.w_m = w_m;
  interval.f_m = f_m;
  interval.dt = ToSeconds(t - t_);
  ekf_.Propagate(t, interval);
  t_ = t;
}

void Estimator::AddImu(const ImuSample& sample) {
  if (has_last_imu_ && sample.t < last_imu_.t) {
    throw std::invalid_argument("Estimator::AddImu: sample at " + std::to_string(sample.t) +
                                " ns is older than the previous one at " +
                                std::to_string(last_imu_.t) + " ns");
  }
  if (!sample.w_WI_I.allFinite() || !sample.f_I.allFinite()) {
    throw std::invalid_argument("Estimator::AddImu: non-finite sample at " +
                                std::to_string(sample.t) + " ns");
  }
  if (!ekf_.initialized()) {
    static_window_.push_back(sample);
    last_imu_ = sample;
    has_last_imu_ = true;
    TryStaticStart();
    return;
  }
  // Mean of the two samples bounding the interval (trapezoidal rule); after a camera frame the
  // interval starts at the frame time, the previous sample still bounds it.
  const Vector3d w_m = has_last_imu_ ? 0.5 * (last_imu_.w_WI_I + sample.w_WI_I) : sample.w_WI_I;
  const Vector3d f_m = has_last_imu_ ? 0.5 * (last_imu_.f_I + sample.f_I) : sample.f_I;
  PropagateTo(sample.t, w_m, f_m);
  last_imu_ = sample;
  has_last_imu_ = true;
}

void Estimator::TryStaticStart() {
  const FilterInitConfig& ic = config_.init;
  const TimeNs span = static_window_.back().t - static_window_.front().t;
  if (span < SecondsToNs(ic.static_duration_s)) return;
  Vector3d w_mean = Vector3d::Zero(), f_mean = Vector3d::Zero();
  for (const ImuSample& s : static_window_) {
    w_mean += s.w_WI_I;
    f_mean += s.f_I;
  }
  const double n = static_cast<double>(static_window_.size());
  w_mean /= n;
  f_mean /= n;
  Vector3d w_var = Vector3d::Zero(), f_var = Vector3d::Zero();
  for (const ImuSample& s : static_window_) {
    w_var += (s.w_WI_I - w_mean).cwiseAbs2();
    f_var += (s.f_I - f_mean).cwiseAbs2();
  }
  w_var /= n;
  f_var /= n;
  const bool is_static = w_var.maxCoeff() <= ic.max_gyro_std * ic.max_gyro_std &&
                         f_var.maxCoeff() <= ic.max_accel_std * ic.max_accel_std &&
                         f_mean.norm() > 0.5 * config_.gravity;
  if (!is_static) {
    static_window_.erase(static_window_.begin());  // slide the window
    return;
  }
  // Roll and pitch: R_WI maps the measured specific force (pointing up) onto +z of W. Yaw of B
  // is defined as zero; B starts at the origin at rest.
  const Matrix3d R_WI0 =
      Eigen::Quaterniond::FromTwoVectors(f_mean.normalized(), Vector3d::UnitZ()).toRotationMatrix();
  const Vector3d rpy_B = so3::ToRollPitchYaw(Eigen::Quaterniond(R_WI0 * R_IB_));
  const Matrix3d R_WB = so3::FromRollPitchYaw(rpy_B[0], rpy_B[1], 0.0).toRotationMatrix();
  const Matrix3d R_WI = R_WB * R_IB_.transpose();
  filter::NavState nav;
  nav.q_WI = Eigen::Quaterniond(R_WI).normalized();
  nav.p_WI = -R_WI * p_IB_;
  nav.b_g = w_mean;
  NavMatrix P = NavMatrix::Zero();
  const auto sq = [](double x) { return x * x; };
  P.block<3, 3>(kPos, kPos) = sq(ic.position_sigma) * Matrix3d::Identity();
  const Vector3d att_var_W(sq(ic.roll_pitch_sigma), sq(ic.roll_pitch_sigma), sq(ic.yaw_sigma));
  P.block<3, 3>(kAtt, kAtt) = R_WI.transpose() * att_var_W.asDiagonal() * R_WI;
  P.block<3, 3>(kVel, kVel) = sq(ic.velocity_sigma) * Matrix3d::Identity();
  P.block<3, 3>(kBg, kBg) = sq(ic.gyro_bias_sigma) * Matrix3d::Identity();
  P.block<3, 3>(kBa, kBa) = sq(ic.accel_bias_sigma) * Matrix3d::Identity();
  t_ = static_window_.back().t;
  ekf_.Initialize(nav, P);
  static_window_.clear();
}

EstimatorUpdateReport Estimator::AddRgbd(const RgbdFrame& frame) {
  if (!front_end_) {
    throw std::logic_error("Estimator::AddRgbd: no front end was given; use AddFeatures");
  }
  const FeatureList features = front_end_->Detect(frame);
  return AddFeatures(frame.t, features, frame.intrinsics, front_end_->Search());
}

EstimatorUpdateReport Estimator::AddFeatures(TimeNs t, const FeatureList& features,
                                             const CameraIntrinsics& intrinsics,
                                             FeatureSearch* search) {
  EstimatorUpdateReport report;
  if (ekf_.initialized()) {
    if (t < t_) {
      throw std::invalid_argument("Estimator::AddFeatures: frame at " + std::to_string(t) +
                                  " ns is older than the filter time " + std::to_string(t_) +
                                  " ns");
    }
    if (has_last_imu_) {
      PropagateTo(t, last_imu_.w_WI_I, last_imu_.f_I);
    } else {
      t_ = t;  // no IMU yet: nothing to predict with, the state is held
    }
  }
  report.frame = ekf_.Update(t, features, intrinsics, search);
  report.status = status();
  return report;
}

EstimatorStatus Estimator::status() const {
  if (!ekf_.initialized()) return EstimatorStatus::kUninitialized;
  return ekf_.divergence().diverged ? EstimatorStatus::kDiverged : EstimatorStatus::kTracking;
}

TrackedFeatureList Estimator::TrackedFeatures() const {
  TrackedFeatureList out;
  if (!ekf_.initialized()) return out;
  for (const filter::FeatureSlot& slot : ekf_.state().slots) {
    if (!slot.active) continue;
    TrackedFeature f;
    f.id = slot.id;
    f.bearing_C = filter::BearingVector(slot.x[0], slot.x[1]);
    f.depth_m = f.bearing_C.z() / slot.x[2];
    f.modality = slot.modality;
    f.age_frames = slot.age_frames;
    out.push_back(f);
  }
  return out;
}

StateEstimate Estimator::Estimate() const {
  StateEstimate out;
  out.t = t_;
  out.status = status();
  if (!ekf_.initialized()) return out;
  const filter::NavState& nav = ekf_.state().nav;
  const Vector3d w_m = has_last_imu_ ? last_imu_.w_WI_I : nav.b_g;
  const BodyEstimate body = BodyFromImu(nav, R_IB_, p_IB_, w_m);
  out.p_WB = body.p_WB;
  out.q_WB = body.q_WB;
  out.v_WB_W = body.v_WB_W;
  out.gyro_bias_I = nav.b_g;
  out.accel_bias_I = nav.b_a;
  const NavMatrix P = ekf_.state().covariance.topLeftCorner<kNavErrorDim, kNavErrorDim>();
  out.covariance = body.d_nav * P * body.d_nav.transpose();
  return out;
}

}  // namespace dve
