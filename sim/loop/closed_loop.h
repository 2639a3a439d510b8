#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "estimator/core/estimate.h"
#include "sim/control/attitude_controller.h"
#include "sim/control/flight_reference.h"
#include "sim/control/handheld_path.h"
#include "sim/control/position_controller.h"
#include "estimator/estimator.h"
#include "sim/loop/clock.h"
#include "sim/loop/loop_summary.h"
#include "sim/loop/run_recorder.h"
#include "sim/loop/track_audit.h"
#include "sim/physics/plant.h"
#include "sim/scenario/scenario_config.h"
#include "sim/sensors/imu_model.h"

namespace dve {

/// What the position controller reads. The controller never sees anything else, so an
/// estimator plugs in here: it consumes the sensor samples of stage 2 and returns its estimate.
class StateFeedback {
 public:
  virtual ~StateFeedback() = default;
  virtual std::string Describe() const = 0;
  /// The state the controller acts on at the present tick.
  virtual StateEstimate Current() const = 0;
};

/// The plant's true p_WB, q_WB and v_WB_W as a tracking estimate with zero covariance: what
/// TruthFeedback reports, and where the estimator under test starts.
StateEstimate EstimateAtTruth(const TruthState& truth);

/// Truth as the estimate (controller tests): the plant's true p_WB, q_WB and v_WB_W.
class TruthFeedback : public StateFeedback {
 public:
  explicit TruthFeedback(const Plant& plant) : plant_(plant) {}
  std::string Describe() const override { return "truth (plant state, no estimator)"; }
  StateEstimate Current() const override;

 private:
  const Plant& plant_;
};

class EstimateFeedback;
class OnboardSensors;

/// Wall time spent in each part of a run [s], for the real-time factor breakdown. Kept apart
/// from LoopSummary because it differs between equal runs.
struct LoopTiming {
  double physics_s = 0.0;    ///< attitude loop, mixer and MuJoCo step (or kinematic placement)
  double render_s = 0.0;     ///< onboard RGB + depth render
  double sensors_s = 0.0;    ///< camera, depth and IMU models
  double front_end_s = 0.0;  ///< feature detection and description
  double filter_s = 0.0;     ///< EKF propagation and updates
  double control_s = 0.0;    ///< position controller
};

/// One camera frame as the estimator-fed loop saw it.
struct FrameRecord {
  EstimatorUpdateReport update;   ///< detected / matched / gated / used by modality
  double mean_grey = 0.0;         ///< mean grey of the image the estimator saw [8-bit DN]
  double render_mean_grey = 0.0;  ///< mean grey of the render before the camera model [DN]
  TrackAuditStats audit;          ///< tracked features against their true landmarks
};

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

/// Taps on what the onboard sensors produce, exactly as the estimator receives it (estimator
/// runs only; for dataset export, sim/dataset). Given to the factory, so that the samples of
/// t = 0, taken while the loop is built, are seen too.
struct SensorTaps {
  /// Every IMU sample, with the plant's truth at its tick.
  std::function<void(const ImuReading&, const TruthState&)> imu;
  /// Every camera frame after the estimator's update: the frame, its record (light, update
  /// report) and the front end's detections.
  std::function<void(const RgbdFrame&, const FrameRecord&, const FeatureList& detections)> camera;
};

/// The closed loop: one ordered step per physics tick (DESIGN.md "The closed loop").
///   1. the plant applies the command held from the last control tick (through the attitude
///      loop at the physics rate) and advances one tick; kinematic variants place the body on
///      its path instead;
///   2. sensors fire on their own schedules and feed the state feedback: in the estimator-fed
///      flight the IMU model at rates.imu_hz goes to Estimator::AddImu, and at rates.camera_hz
///      the onboard camera is rendered, passed through the low-light camera and D435 depth
///      models and goes to the front end and the filter (the truth-fed and hand-held variants
///      have no sensors in the loop);
///   3. the position controller fires at its rate, reads only the feedback, and its command is
///      held from the next tick on (one tick of command delay, kCommandDelayTicks);
///   4. the recorder logs truth, reference and commands at the control rate.
/// Variants are the factory functions below.
class ClosedLoop {
 public:
  static constexpr int kCommandDelayTicks = 1;

  /// MPC + attitude loop flying the plant on its true state (control.feedback: truth).
  static std::unique_ptr<ClosedLoop> TruthFedFlight(const Scenario& scenario,
                                                    RunRecorder* recorder);
  /// MPC + attitude loop flying the plant on the estimator's output (control.feedback:
  /// estimate). The estimator starts from the true state at t = 0 (EstimateFeedback), with
  /// estimator.filter.extrinsics replaced by the vehicle model's camera and IMU mounting.
  static std::unique_ptr<ClosedLoop> EstimatorFedFlight(const Scenario& scenario,
                                                        RunRecorder* recorder,
                                                        SensorTaps taps = {});
  /// The sensor unit carried along reference.handheld, moved kinematically; no controller.
  /// With control.feedback: estimate the sensors and the estimator run along (as in the
  /// estimator-fed flight), and their estimate is recorded; nothing reads it.
  static std::unique_ptr<ClosedLoop> HandheldPathRun(const Scenario& scenario,
                                                     RunRecorder* recorder,
                                                     SensorTaps taps = {});
  /// The variant the scenario asks for (reference.kind handheld, else control.feedback).
  /// `taps` see the sensors of the variants that have them.
  static std::unique_ptr<ClosedLoop> ForScenario(const Scenario& scenario,
                                                 RunRecorder* recorder, SensorTaps taps = {});

  ~ClosedLoop();

  /// Stages, rates, frames and seed, as printed at start.
  std::string Wiring() const;
  const std::string& variant() const { return variant_; }
  /// True for the flight variants (the plant flown by the controller), false for a path
  /// carried by hand.
  bool flies() const { return !path_.has_value(); }

  /// Called with every camera frame after the estimator's update (estimator runs only): the
  /// frame, the front end's detections and the estimator. For `dve run --video`.
  using FrameObserver =
      std::function<void(const RgbdFrame&, const FeatureList& detections, const Estimator&)>;
  void ObserveFrames(FrameObserver observer) { frame_observer_ = std::move(observer); }
  /// Called with every camera frame's depth and camera poses after the estimator's update
  /// (estimator runs only). For the run's maps.
  using DepthObserver = std::function<void(const DepthObservation&)>;
  void ObserveDepth(DepthObserver observer) { depth_observer_ = std::move(observer); }

  /// One physics tick through stages 1-4.
  void Step();
  /// Steps until the scenario's duration, or until the run stops early (stopped()).
  void Run();
  /// True once a divergence, a loss or a crash ended the run (summary().stop says which).
  bool stopped() const { return summary_.stop != EarlyStop::kNone; }
  /// The scenario as it runs: the file's, with the estimator's extrinsics replaced by the
  /// vehicle model's mounting (estimator runs). What a run directory's scenario.yaml holds.
  const Scenario& scenario() const { return scenario_; }

  TimeNs now_ns() const { return clock_.now_ns(); }
  const Plant& plant() const { return plant_; }
  const LoopSummary& summary() const;
  /// Wall time per part of the run so far.
  const LoopTiming& timing() const { return timing_; }
  /// Every camera frame so far (estimator runs only).
  const std::vector<FrameRecord>& frames() const { return frames_; }
  /// The estimator (estimator runs only, else null).
  const Estimator* estimator() const;
  /// The attitude command the plant applies on the next tick.
  const AttitudeCommand& held_command() const { return held_command_; }

 private:
  ClosedLoop(const Scenario& scenario, std::string variant, RunRecorder* recorder);
  void ControlAndRecord();  // stages 3 and 4 at the present tick
  void SenseAndEstimate();  // stage 2 at the present tick
  /// Puts the vehicle at the world's start pose at rest and builds the flight reference and
  /// the position and attitude controllers (shared by the flight variants).
  void StartFlight();
  void AttachEstimator();
  /// Ends the run early when the estimator diverged, is lost, or the vehicle crashed.
  void CheckStopConditions();
  void StopEarly(EarlyStop why, std::string reason);
  DepthObservation ObserveDepthOf(const RgbdFrame& frame) const;
  std::string SensorWiring() const;   // onboard sensors and the estimator, started from the truth

  Scenario scenario_;
  std::string variant_;
  RunRecorder* recorder_;
  Plant plant_;
  TickClock clock_;
  Schedule control_schedule_;
  TimeNs end_ns_;

  // Flights.
  std::optional<FlightReference> reference_;
  std::unique_ptr<StateFeedback> feedback_;
  std::unique_ptr<PositionController> position_controller_;
  std::unique_ptr<AttitudeController> attitude_controller_;
  AttitudeCommand held_command_;     // applied by the plant on this tick
  AttitudeCommand pending_command_;  // computed at the last control tick, held from the next
  Eigen::VectorXd rotor_thrusts_N_;  // what the attitude loop asked of the rotors last tick
  // Estimator-fed flights.
  std::unique_ptr<OnboardSensors> sensors_;
  EstimateFeedback* estimate_feedback_ = nullptr;  // the feedback_, when it is the estimate
  Schedule imu_schedule_;
  Schedule camera_schedule_;
  std::vector<FrameRecord> frames_;
  FrameObserver frame_observer_;
  DepthObserver depth_observer_;
  SensorTaps taps_;
  TrackAudit track_audit_;
  // Hand-held runs.
  std::optional<HandheldPath> path_;

  bool airborne_ = false;  // clear of the world's geometry since the start (crash detection)
  mutable LoopSummary summary_;
  LoopTiming timing_;
  double squared_error_sum_ = 0.0;
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
};

}  // namespace dve
