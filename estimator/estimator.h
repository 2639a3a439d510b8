#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "estimator/core/estimate.h"
#include "estimator/core/measurements.h"
#include "estimator/features/feature.h"
#include "estimator/filter/filter_config.h"
#include "estimator/filter/frame_report.h"
#include "estimator/filter/robocentric_ekf.h"
#include "estimator/front_end.h"
#include "estimator/tracked_feature.h"

/// The estimator of the paper behind one small interface: IMU samples and RGB-D frames in,
/// the pose of the body B in the world W with its covariance out.
namespace dve {

/// One camera update as the estimator reports it.
struct EstimatorUpdateReport {
  EstimatorStatus status = EstimatorStatus::kUninitialized;  ///< after the update
  filter::FrameReport frame;                                  ///< counts by modality
};

class Estimator {
 public:
  /// Throws ConfigError on an invalid config. `front_end` may be null when frames come in as
  /// features (AddFeatures) only.
  explicit Estimator(const FilterConfig& config, std::unique_ptr<FrontEnd> front_end = nullptr);

  /// Starts from a given state of B (its covariance in StateEstimate's order) instead of a
  /// static period. The velocity of I is derived with the latest rate, or none yet.
  void InitializeFromState(const StateEstimate& state);

  /// One IMU sample. Before the start, samples fill the static window (start from rest, gravity
  /// from the mean specific force); after it, each propagates the filter from the previous
  /// sample (mean of the two samples over the interval). Throws std::invalid_argument if
  /// samples go back in time.
  void AddImu(const ImuSample& sample);

  /// One RGB-D frame through the front end. Throws std::logic_error without a front end.
  EstimatorUpdateReport AddRgbd(const RgbdFrame& frame);

  /// The features of one frame at time t. The filter is first brought to t with the latest
  /// IMU sample held. Throws std::invalid_argument for a frame older than the filter.
  /// Tracked features are matched by `search` (guided matching in the frame the features came
  /// from) when given, else among `features`.
  EstimatorUpdateReport AddFeatures(TimeNs t, const FeatureList& features,
                                    const CameraIntrinsics& intrinsics,
                                    FeatureSearch* search = nullptr);

  /// X_WB, v_WB_W, biases and the 15x15 covariance (estimate.h order) at the filter's time.
  StateEstimate Estimate() const;
  EstimatorStatus status() const;
  /// The features the filter tracks now, in slot order (empty before the start).
  TrackedFeatureList TrackedFeatures() const;
  /// When and why the filter diverged (diverged == false otherwise).
  const filter::Divergence& divergence() const { return ekf_.divergence(); }
  const filter::RobocentricEkf& filter() const { return ekf_; }
  TimeNs time() const { return t_; }

 private:
  void TryStaticStart();
  void PropagateTo(TimeNs t, const Eigen::Vector3d& w_m, const Eigen::Vector3d& f_m);

  FilterConfig config_;
  std::unique_ptr<FrontEnd> front_end_;
  filter::RobocentricEkf ekf_;
  Eigen::Matrix3d R_IB_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_IB_ = Eigen::Vector3d::Zero();
  std::vector<ImuSample> static_window_;
  bool has_last_imu_ = false;
  ImuSample last_imu_;
  TimeNs t_ = 0;
};

/// The body-frame estimate of an IMU-frame filter state (p_IB, R_IB: B in I; w_I the bias-free
/// rate [rad/s]) and the Jacobian of the estimate's error (estimate.h order) with respect to
/// the filter's nav error (filter_state.h order). Public for the Jacobian tests.
struct BodyEstimate {
  Eigen::Vector3d p_WB, v_WB_W;
  Eigen::Quaterniond q_WB;
  Eigen::Matrix<double, kNavErrorDim, kNavErrorDim> d_nav;
};
BodyEstimate BodyFromImu(const filter::NavState& nav, const Eigen::Matrix3d& R_IB,
                         const Eigen::Vector3d& p_IB, const Eigen::Vector3d& w_m);

}  // namespace dve
