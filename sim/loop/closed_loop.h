#pragma once

#include <memory>
#include <string>
#include <vector>

#include "estimator/estimator.h"
#include "sim/loop/clock.h"
#include "sim/loop/loop_summary.h"
#include "sim/loop/loop_timing.h"
#include "sim/loop/motion_stage.h"
#include "sim/loop/onboard_estimation.h"
#include "sim/loop/sensor_stage.h"
#include "sim/loop/run_recorder.h"
#include "sim/loop/state_feedback.h"
#include "sim/physics/plant.h"
#include "sim/scenario/scenario_config.h"

namespace dve {

/// The closed loop: one ordered step per physics tick (DESIGN.md "The closed loop").
///   1. the motion stage moves the plant one tick: a flight applies the command held from the
///      last control tick through the attitude loop and steps MuJoCo (RotorFlight); a unit
///      carried by hand is placed on its path (CarriedPath);
///   2. the onboard sensors fire on their own schedules into the estimator (OnboardEstimation)
///      or, recording without one, into taps alone (OnboardSensing); the plain truth-fed
///      flight has no sensors in the loop;
///   3. a flight's position controller fires at its rate, reads only the feedback (the truth
///      or the estimate), and its command is held from the next tick on (one tick of command
///      delay);
///   4. the recorder logs truth, estimate, reference and commands at the control rate.
/// The variants are these stages put together by the factory functions below.
class ClosedLoop {
 public:
  /// MPC + attitude loop flying the plant on its true state (control.feedback: truth).
  static std::unique_ptr<ClosedLoop> TruthFedFlight(const Scenario& scenario,
                                                    RunRecorder* recorder);
  /// MPC + attitude loop flying the plant on the estimator's output (control.feedback:
  /// estimate). The estimator starts from the true state at t = 0, with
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

  /// The truth-fed flight with the onboard sensors running into `taps` and no estimator:
  /// what a benchmark sequence records, so that its flight cannot depend on the estimator.
  static std::unique_ptr<ClosedLoop> TruthFedSensorFlight(const Scenario& scenario,
                                                          RunRecorder* recorder,
                                                          SensorTaps taps);
  /// The hand-held path with the onboard sensors running into `taps` and no estimator.
  static std::unique_ptr<ClosedLoop> HandheldSensorPath(const Scenario& scenario,
                                                        RunRecorder* recorder, SensorTaps taps);
  /// The variant a dataset records: the scenario's own where an estimator runs
  /// (control.feedback: estimate), else its motion with the sensors into `taps` alone.
  static std::unique_ptr<ClosedLoop> ForRecording(const Scenario& scenario,
                                                  RunRecorder* recorder, SensorTaps taps);

  ~ClosedLoop();

  /// Stages, rates, frames and seed, as printed at start.
  std::string Wiring() const;
  const std::string& variant() const { return variant_; }
  /// True for the flight variants (the plant flown by the controller), false for a path
  /// carried by hand.
  bool flies() const { return motion_->flies(); }

  /// Called with every camera frame after the estimator's update (estimator runs only): the
  /// frame, the front end's detections and the estimator. For `dve run --video`.
  using FrameObserver = OnboardEstimation::FrameObserver;
  void ObserveFrames(FrameObserver observer);
  /// Called with every camera frame's depth and camera poses after the estimator's update
  /// (estimator runs only). For the run's maps.
  using DepthObserver = OnboardEstimation::DepthObserver;
  void ObserveDepth(DepthObserver observer);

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
  /// Every camera frame so far (estimator runs only, else empty).
  const std::vector<FrameRecord>& frames() const;
  /// The estimator (estimator runs only, else null).
  const Estimator* estimator() const;

 private:
  ClosedLoop(const Scenario& scenario, std::string variant, RunRecorder* recorder);
  /// Puts the vehicle at the world's start pose, at rest (the flight variants).
  void PlaceAtStart();
  /// Stage 2 for the variants with an estimator; the scenario records its configuration.
  void AttachEstimation(SensorTaps taps);
  /// Stage 2 for the variants that record the sensors without an estimator; the scenario
  /// records the model's mounting as the estimator's extrinsics (what replay then uses).
  void AttachSensing(SensorTaps taps);
  /// Stages 2-4 at t = 0, so that the first command and sample exist before the first tick.
  void Begin();
  void ControlAndRecord();  // stages 3 and 4 at the present tick
  /// Ends the run early when the estimator diverged, is lost, or the vehicle crashed.
  void CheckStopConditions();
  void StopEarly(EarlyStop why, std::string reason);

  Scenario scenario_;
  std::string variant_;
  RunRecorder* recorder_;
  Plant plant_;
  TickClock clock_;
  Schedule control_schedule_;
  TimeNs end_ns_;

  std::unique_ptr<SensorStage> sensors_;  // stage 2, where sensors run
  OnboardEstimation* estimation_ = nullptr;  // the same stage, where it feeds an estimator
  std::unique_ptr<TruthFeedback> truth_feedback_;  // what a truth-fed flight reads
  std::unique_ptr<MotionStage> motion_;            // stages 1 and 3

  bool airborne_ = false;  // clear of the world's geometry since the start (crash detection)
  mutable LoopSummary summary_;
  LoopTiming timing_;
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
};

}  // namespace dve
