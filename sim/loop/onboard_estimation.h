#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "estimator/estimator.h"
#include "sim/loop/clock.h"
#include "sim/loop/estimate_feedback.h"
#include "sim/loop/loop_summary.h"
#include "sim/loop/loop_timing.h"
#include "sim/loop/onboard_sensors.h"
#include "sim/loop/run_recorder.h"
#include "sim/loop/sensor_stage.h"
#include "sim/loop/track_audit.h"
#include "sim/physics/plant.h"
#include "sim/scenario/scenario_config.h"

namespace dve {

/// One camera frame's depth and the camera poses it was seen from, for map building
/// (estimator runs only, sim/mapping).
struct DepthObservation {
  TimeNs t = 0;                  ///< frame time [ns]
  CameraIntrinsics intrinsics;   ///< of both depth images, registered to the colour camera
  cv::Mat depth_m;               ///< D435 depth the estimator received, CV_32FC1 [m], 0 = none
  cv::Mat true_depth_m;          ///< noise-free render depth, same layout
  /// C in W from the estimate after this frame's update, through the true mounting X_BC.
  Eigen::Isometry3d X_WC_estimate = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WC_true = Eigen::Isometry3d::Identity();  ///< C in W from the plant
  bool estimate_diverged = false;  ///< the estimator has declared divergence (it stopped)
};

/// Stage 2 of the closed loop where an estimator runs: the onboard sensors fire on their own
/// schedules (the IMU model at rates.imu_hz into Estimator::AddImu; at rates.camera_hz the
/// render through the low-light camera and D435 depth models into the front end and the
/// filter). A frame stamped late (sensors.camera_timing) reaches the estimator at the first
/// tick at or after its stamp, after that tick's IMU sample, so the estimator gets every
/// sample in stamp order, as a replay of the run's dataset gives them. The estimator's
/// estimate is the feedback a flight's controller reads.
class OnboardEstimation : public SensorStage {
 public:
  /// Mounts the sensors on `plant` (which must outlive this) and starts the estimator from the
  /// plant's present truth. The estimator runs with `scenario.estimator`, its extrinsics
  /// replaced by the vehicle model's camera and IMU mounting (config()). `taps` see every
  /// sample.
  OnboardEstimation(const Scenario& scenario, Plant& plant, SensorTaps taps = {});

  /// The estimator's configuration as it runs.
  const EstimatorConfig& config() const { return feedback_.config(); }
  const FilterExtrinsicsConfig& mounting() const override { return config().filter.extrinsics; }
  const StateFeedback& feedback() const { return feedback_; }
  const Estimator& estimator() const { return feedback_.estimator(); }
  /// Every camera frame so far.
  const std::vector<FrameRecord>& frames() const { return frames_; }

  using FrameObserver =
      std::function<void(const RgbdFrame&, const FeatureList& detections, const Estimator&)>;
  void ObserveFrames(FrameObserver observer) { frame_observer_ = std::move(observer); }
  using DepthObserver = std::function<void(const DepthObservation&)>;
  void ObserveDepth(DepthObserver observer) { depth_observer_ = std::move(observer); }

  /// Stage 2 at `t`: each sensor whose schedule fires, and a frame whose stamp has come, into
  /// the estimator; wall time into `timing`, counts into `summary`, frames into `recorder`
  /// (when there is one).
  void SenseAt(TimeNs t, LoopTiming& timing, LoopSummary& summary, RunRecorder* recorder) override;
  /// Stage 4 at a control tick: the estimate's error into `summary` and the estimate into
  /// `recorder`.
  void Record(const TruthState& truth, LoopSummary& summary, RunRecorder* recorder) const;
  /// The estimator's divergence report into `summary`.
  void Summarise(LoopSummary& summary) const;
  /// The position error of the present estimate against `truth` [m].
  double PositionError(const TruthState& truth) const;

  std::string Wiring(const Scenario& scenario) const override;

 private:
  /// A frame captured and not yet given to the estimator, with the camera pose it was
  /// exposed from (the track audit and the map compare against that pose).
  struct CapturedFrame {
    RgbdFrame frame;
    Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  };

  void Deliver(const CapturedFrame& captured, LoopTiming& timing, LoopSummary& summary,
               RunRecorder* recorder);
  DepthObservation ObserveDepthOf(const CapturedFrame& captured) const;

  const Plant& plant_;
  OnboardSensors sensors_;
  EstimateFeedback feedback_;
  Schedule imu_schedule_;
  Schedule camera_schedule_;
  TrackAudit track_audit_;
  std::optional<CapturedFrame> pending_;  ///< at most one: its stamp is under a period late
  std::vector<FrameRecord> frames_;
  SensorTaps taps_;
  FrameObserver frame_observer_;
  DepthObserver depth_observer_;
};

}  // namespace dve
