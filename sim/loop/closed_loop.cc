#include "sim/loop/closed_loop.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "estimator/core/assert.h"
#include "estimator/core/so3.h"
#include "sim/loop/estimate_feedback.h"
#include "sim/loop/onboard_sensors.h"
#include "sim/loop/vehicle_geometry.h"
#include "sim/loop/wall_time.h"

namespace dve {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

KinematicState ToKinematicState(const KinematicSample& s) {
  KinematicState k;
  k.p_WB = s.p_WB;
  k.q_WB = s.q_WB;
  k.v_WB_W = s.v_WB_W;
  k.w_WB_B = s.w_WB_B;
  k.a_WB_W = s.a_WB_W;
  k.alpha_WB_B = s.dw_WB_B;
  return k;
}

double Degrees(double rad) { return rad / kDegToRad; }

// The estimator's extrinsics from the vehicle model at its present pose: C and B in I.
FilterExtrinsicsConfig ModelExtrinsics(const TruthState& truth, const Eigen::Isometry3d& X_WC) {
  const Eigen::Matrix3d R_IW = truth.q_WI.conjugate().toRotationMatrix();
  FilterExtrinsicsConfig e;
  e.p_IC_m = R_IW * (X_WC.translation() - truth.p_WI);
  e.rpy_IC_deg = so3::ToRollPitchYaw(Eigen::Quaterniond(R_IW * X_WC.linear())).unaryExpr(&Degrees);
  e.p_IB_m = R_IW * (truth.p_WB - truth.p_WI);
  e.rpy_IB_deg =
      so3::ToRollPitchYaw(Eigen::Quaterniond(R_IW * truth.q_WB.toRotationMatrix()))
          .unaryExpr(&Degrees);
  return e;
}

}  // namespace

StateEstimate EstimateAtTruth(const TruthState& truth) {
  StateEstimate x;
  x.t = truth.t;
  x.status = EstimatorStatus::kTracking;
  x.p_WB = truth.p_WB;
  x.q_WB = truth.q_WB;
  x.v_WB_W = truth.v_WB_W;
  x.covariance.setZero();
  return x;
}

StateEstimate TruthFeedback::Current() const { return EstimateAtTruth(plant_.Truth()); }

ClosedLoop::ClosedLoop(const Scenario& scenario, std::string variant, RunRecorder* recorder)
    : scenario_(scenario),
      variant_(std::move(variant)),
      recorder_(recorder),
      plant_(Plant::Load(WorldModelFiles(scenario.world), scenario.rates.physics_period_ns())),
      clock_(scenario.rates.physics_period_ns()),
      control_schedule_("control", scenario.rates.control_period_ns()),
      end_ns_(SecondsToNs(scenario.duration_s)),
      imu_schedule_("imu", scenario.rates.imu_period_ns()),
      camera_schedule_("camera", scenario.rates.camera_period_ns()) {}

ClosedLoop::~ClosedLoop() = default;

const Estimator* ClosedLoop::estimator() const {
  return estimate_feedback_ ? &estimate_feedback_->estimator() : nullptr;
}

std::unique_ptr<ClosedLoop> ClosedLoop::TruthFedFlight(const Scenario& scenario,
                                                       RunRecorder* recorder) {
  std::unique_ptr<ClosedLoop> loop(new ClosedLoop(scenario, "truth_fed_flight", recorder));
  loop->StartFlight();
  loop->feedback_ = std::make_unique<TruthFeedback>(loop->plant_);
  loop->ControlAndRecord();  // the first command exists before the first tick
  loop->held_command_ = loop->pending_command_;
  return loop;
}

std::unique_ptr<ClosedLoop> ClosedLoop::EstimatorFedFlight(const Scenario& scenario,
                                                            RunRecorder* recorder) {
  std::unique_ptr<ClosedLoop> loop(new ClosedLoop(scenario, "estimator_fed_flight", recorder));
  loop->StartFlight();
  loop->AttachEstimator();
  loop->SenseAndEstimate();  // the IMU sample and the frame of t = 0
  loop->ControlAndRecord();
  loop->held_command_ = loop->pending_command_;
  loop->timing_ = LoopTiming{};  // Run() is timed; the start (and its first render) is not
  return loop;
}

void ClosedLoop::StartFlight() {
  const WorldConfig& world = scenario_.world;
  plant_.Reset(world.start_p_WB, so3::FromRollPitchYaw(0.0, 0.0, world.start_yaw_deg * kDegToRad));
  reference_.emplace(MakeFlightReference(scenario_.reference, world.start_p_WB));
  position_controller_ = std::make_unique<PositionController>(
      scenario_.control.mpc, ToSeconds(scenario_.rates.control_period_ns()));
  attitude_controller_ =
      std::make_unique<AttitudeController>(scenario_.control.attitude, VehicleGeometry(plant_));
  rotor_thrusts_N_ = plant_.rotors().thrust_N();
  last_position_ = plant_.Truth().p_WB;
}

void ClosedLoop::AttachEstimator() {
  sensors_ = std::make_unique<OnboardSensors>(scenario_, plant_);
  EstimatorConfig estimator = scenario_.estimator;
  estimator.filter.extrinsics = ModelExtrinsics(plant_.Truth(), sensors_->CameraPose());
  scenario_.estimator = estimator;  // the configuration that runs is the one recorded
  auto feedback = std::make_unique<EstimateFeedback>(estimator);
  feedback->Start(plant_.Truth());
  estimate_feedback_ = feedback.get();
  feedback_ = std::move(feedback);
}

std::unique_ptr<ClosedLoop> ClosedLoop::HandheldPathRun(const Scenario& scenario,
                                                        RunRecorder* recorder) {
  std::unique_ptr<ClosedLoop> loop(new ClosedLoop(scenario, "handheld_path", recorder));
  loop->path_.emplace(scenario.reference.handheld);
  const KinematicSample start = loop->path_->At(0.0);
  loop->plant_.Reset(start.p_WB, start.q_WB);
  loop->last_position_ = start.p_WB;
  if (scenario.control.feedback == "estimate") {
    loop->AttachEstimator();
    loop->SenseAndEstimate();
  }
  loop->ControlAndRecord();
  loop->timing_ = LoopTiming{};
  return loop;
}

std::unique_ptr<ClosedLoop> ClosedLoop::ForScenario(const Scenario& scenario,
                                                    RunRecorder* recorder) {
  if (scenario.reference.kind == "handheld") return HandheldPathRun(scenario, recorder);
  if (scenario.control.feedback == "estimate") return EstimatorFedFlight(scenario, recorder);
  return TruthFedFlight(scenario, recorder);
}

std::string ClosedLoop::SensorWiring() const {
  if (!sensors_) return "  2. sensors    none in this variant\n";
  const RatesConfig& r = scenario_.rates;
  const FilterExtrinsicsConfig& e = estimator()->filter().config().extrinsics;
  std::ostringstream out;
  out << "  2. sensors    " << r.imu_hz << " Hz  IMU model at site 'imu' (stream 'imu') -> "
      << "Estimator::AddImu\n"
      << "               " << r.camera_hz << " Hz  render '" << scenario_.render.camera << "' "
      << scenario_.render.width_px << "x" << scenario_.render.height_px
      << (scenario_.render.shadows ? " (shadows)" : "") << " -> low-light camera "
      << "(illuminance scale " << scenario_.sensors.camera.illuminance_scale
      << ", stream 'camera') + D435 depth (stream 'depth') -> front end (gamma "
      << scenario_.estimator.features.selection.gamma << ") -> EKF\n"
      << "               estimator W = plant W at t = 0 (started from the true state); "
      << "extrinsics from the model: p_IC " << e.p_IC_m.transpose() << " m, rpy_IC "
      << e.rpy_IC_deg.transpose() << " deg\n";
  return out.str();
}

std::string ClosedLoop::Wiring() const {
  std::ostringstream out;
  const RatesConfig& r = scenario_.rates;
  out << "run " << scenario_.name << " (" << variant_ << "), seed " << scenario_.seed << ", "
      << scenario_.duration_s << " s\n";
  out << "  frames: W world z-up, B body x-fwd y-left z-up (MuJoCo body 'vehicle'), "
         "truth at B and at site 'imu'\n";
  out << "  models: ";
  out << scenario_.world.model << " + ";
  for (const std::string& prop : scenario_.world.props) out << prop << " + ";
  out << scenario_.world.vehicle << " ";
  out << "(" << plant_.MassKg() << " kg, " << plant_.RotorCount() << " rotors)\n";
  if (path_) {
    out << "  1. plant      " << r.physics_hz << " Hz  kinematic: body placed on the hand-held "
        << "path (" << path_->duration_s() << " s), truth from its analytic derivatives\n";
    out << SensorWiring();
    out << "  3. control    none (carried by hand)\n";
  } else {
    out << "  1. plant      " << r.physics_hz << " Hz  attitude loop (true attitude and rates) "
        << "+ mixer -> rotor lag -> MuJoCo step; command held from the last control tick ("
        << kCommandDelayTicks << " tick delay)\n";
    out << SensorWiring();
    out << "  3. control    " << r.control_hz << " Hz  linear MPC ("
        << scenario_.control.mpc.horizon_steps
        << " x " << scenario_.control.mpc.prediction_step_s << " s, ALGLIB QuickQP, LQR fallback) "
        << "on " << feedback_->Describe() << "; reference " << scenario_.reference.kind << " ("
        << reference_->end_time_s() << " s)\n";
  }
  out << "  4. recorder   " << r.control_hz << " Hz  "
      << (recorder_ ? recorder_->directory() : std::string("(not recording)")) << "\n";
  return out.str();
}

void ClosedLoop::ControlAndRecord() {
  const TimeNs t = clock_.now_ns();
  if (!control_schedule_.FiresAt(t)) return;
  const TruthState& truth = plant_.Truth();
  const double t_s = ToSeconds(t);

  // 3. Control: reads only the feedback.
  FlightReferencePoint reference_point;
  const WallClock::time_point control_start = WallClock::now();
  if (position_controller_) {
    pending_command_ = position_controller_->Update(t_s, feedback_->Current(), *reference_);
    reference_point = reference_->At(t_s);
  }
  timing_.control_s += SecondsSince(control_start);

  // 4. Record and summarise.
  ++summary_.samples;
  const Eigen::Vector3d rpy = so3::ToRollPitchYaw(truth.q_WB);
  summary_.max_abs_roll_rad = std::max(summary_.max_abs_roll_rad, std::fabs(rpy.x()));
  summary_.max_abs_pitch_rad = std::max(summary_.max_abs_pitch_rad, std::fabs(rpy.y()));
  summary_.path_length_m += (truth.p_WB - last_position_).norm();
  last_position_ = truth.p_WB;
  if (position_controller_) {
    const double error = (truth.p_WB - reference_point.p_W).norm();
    squared_error_sum_ += error * error;
    summary_.tracking_max_m = std::max(summary_.tracking_max_m, error);
  }
  if (estimate_feedback_) {
    const double error = (feedback_->Current().p_WB - truth.p_WB).norm();
    summary_.max_position_error_m = std::max(summary_.max_position_error_m, error);
  }
  if (recorder_) {
    recorder_->RecordTruth(truth);
    if (estimate_feedback_) recorder_->RecordEstimate(feedback_->Current());
    if (position_controller_) {
      recorder_->RecordFlight(t, reference_point, pending_command_, position_controller_->trace(),
                              rotor_thrusts_N_);
    }
  }
}

void ClosedLoop::SenseAndEstimate() {
  if (!sensors_) return;
  const TimeNs t = clock_.now_ns();
  if (imu_schedule_.FiresAt(t)) {
    WallClock::time_point start = WallClock::now();
    const ImuReading reading = sensors_->SampleImu();
    timing_.sensors_s += SecondsSince(start);
    start = WallClock::now();
    estimate_feedback_->AddImu(reading.sample);
    timing_.filter_s += SecondsSince(start);
    ++summary_.imu_samples;
  }
  if (camera_schedule_.FiresAt(t)) {
    double render_s = 0.0, models_s = 0.0, front_end_s = 0.0, filter_s = 0.0;
    const RgbdFrame frame = sensors_->CaptureRgbd(&render_s, &models_s);
    FrameRecord record;
    record.update = estimate_feedback_->AddRgbd(frame, &front_end_s, &filter_s);
    record.mean_grey = sensors_->last_mean_grey();
    record.render_mean_grey = sensors_->last_render_mean_grey();
    record.audit = track_audit_.Update(estimate_feedback_->estimator().TrackedFeatures(),
                                       frame.intrinsics, sensors_->last_true_depth(),
                                       sensors_->CameraPose());
    timing_.render_s += render_s;
    timing_.sensors_s += models_s;
    timing_.front_end_s += front_end_s;
    timing_.filter_s += filter_s;
    ++summary_.camera_frames;
    frames_.push_back(record);
    if (frame_observer_) {
      frame_observer_(frame, estimate_feedback_->last_detections(),
                      estimate_feedback_->estimator());
    }
    if (depth_observer_) depth_observer_(ObserveDepthOf(frame));
    if (recorder_) {
      recorder_->RecordFrame(record.update.frame, record.mean_grey, record.render_mean_grey,
                             record.audit);
    }
  }
}

DepthObservation ClosedLoop::ObserveDepthOf(const RgbdFrame& frame) const {
  const TruthState& truth = plant_.Truth();
  const StateEstimate estimate = feedback_->Current();
  const Eigen::Isometry3d X_WB_true = Eigen::Translation3d(truth.p_WB) * truth.q_WB;
  const Eigen::Isometry3d X_WB_estimate = Eigen::Translation3d(estimate.p_WB) * estimate.q_WB;
  DepthObservation o;
  o.t = frame.t;
  o.intrinsics = frame.intrinsics;
  o.depth_m = frame.depth;
  o.true_depth_m = sensors_->last_true_depth();
  o.X_WC_true = sensors_->CameraPose();
  o.X_WC_estimate = X_WB_estimate * (X_WB_true.inverse() * o.X_WC_true);
  o.estimate_diverged = estimate_feedback_->estimator().divergence().diverged;
  return o;
}

void ClosedLoop::Step() {
  // 1. Plant: the command computed at the last control tick is applied from this tick on.
  const WallClock::time_point physics_start = WallClock::now();
  if (path_) {
    plant_.StepKinematic(ToKinematicState(path_->At(ToSeconds(clock_.now_ns() +
                                                                clock_.period_ns()))));
  } else {
    held_command_ = pending_command_;
    const TruthState& truth = plant_.Truth();
    const MixerResult mixed = attitude_controller_->Update(
        held_command_, truth.q_WB, truth.w_WB_B, ToSeconds(clock_.period_ns()));
    rotor_thrusts_N_ = mixed.thrusts_N;
    plant_.SetRotorCommands(mixed.thrusts_N);
    plant_.Step();
  }
  clock_.Advance();
  DVE_DEMAND(plant_.time_ns() == clock_.now_ns());
  timing_.physics_s += SecondsSince(physics_start);

  // 2. Sensors into the estimator (estimator-fed flights only).
  SenseAndEstimate();

  // 3 and 4.
  ControlAndRecord();
  CheckStopConditions();
}

void ClosedLoop::Run() {
  while (clock_.now_ns() < end_ns_ && !stopped()) Step();
}

void ClosedLoop::StopEarly(EarlyStop why, std::string reason) {
  summary_.stop = why;
  summary_.stop_t_s = ToSeconds(clock_.now_ns());
  summary_.stop_reason = std::move(reason);
}

void ClosedLoop::CheckStopConditions() {
  const OutcomeConfig& outcome = scenario_.outcome;
  if (estimate_feedback_) {
    const filter::Divergence& d = estimate_feedback_->estimator().divergence();
    if (d.diverged) return StopEarly(EarlyStop::kDiverged, d.reason);
    if (outcome.lost_error_m > 0.0 && control_schedule_.FiresAt(clock_.now_ns())) {
      const double error = (feedback_->Current().p_WB - plant_.Truth().p_WB).norm();
      if (error > outcome.lost_error_m) {
        char reason[128];
        std::snprintf(reason, sizeof reason, "position error %.3f m > lost_error_m %.3f m",
                      error, outcome.lost_error_m);
        return StopEarly(EarlyStop::kLost, reason);
      }
    }
  }
  if (outcome.detect_crashes && !path_) {
    // A vehicle that starts on its skids touches the floor until it lifts off: only a touch
    // after it has been clear of everything is a crash.
    const std::string geom = plant_.WorldGeomInContact();
    if (geom.empty()) {
      airborne_ = true;
    } else if (airborne_) {
      StopEarly(EarlyStop::kCrashed, "touched world geom '" + geom + "'");
    }
  }
}

const LoopSummary& ClosedLoop::summary() const {
  summary_.ticks = clock_.tick();
  summary_.simulated_s = ToSeconds(clock_.now_ns());
  summary_.tracking_rms_m =
      summary_.samples > 0 && position_controller_
          ? std::sqrt(squared_error_sum_ / static_cast<double>(summary_.samples))
          : 0.0;
  if (position_controller_) summary_.controller = position_controller_->report();
  if (attitude_controller_) {
    summary_.mixer_saturated_ticks = attitude_controller_->saturated_ticks();
  }
  if (estimate_feedback_) {
    const filter::Divergence& d = estimate_feedback_->estimator().divergence();
    summary_.diverged = d.diverged;
    summary_.divergence_t_s = d.diverged ? ToSeconds(d.t) : 0.0;
    summary_.divergence_reason = d.reason;
  }
  return summary_;
}

}  // namespace dve
