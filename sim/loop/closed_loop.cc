#include "sim/loop/closed_loop.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "estimator/core/assert.h"
#include "estimator/core/so3.h"
#include "sim/loop/onboard_sensing.h"
#include "sim/loop/wall_time.h"

namespace dve {

ClosedLoop::ClosedLoop(const Scenario& scenario, std::string variant, RunRecorder* recorder)
    : scenario_(scenario),
      variant_(std::move(variant)),
      recorder_(recorder),
      plant_(Plant::Load(WorldModelFiles(scenario.world), scenario.rates.physics_period_ns())),
      clock_(scenario.rates.physics_period_ns()),
      control_schedule_("control", scenario.rates.control_period_ns()),
      end_ns_(SecondsToNs(scenario.duration_s)) {}

ClosedLoop::~ClosedLoop() = default;

std::unique_ptr<ClosedLoop> ClosedLoop::TruthFedFlight(const Scenario& scenario,
                                                       RunRecorder* recorder) {
  std::unique_ptr<ClosedLoop> loop(new ClosedLoop(scenario, "truth_fed_flight", recorder));
  loop->PlaceAtStart();
  loop->truth_feedback_ = std::make_unique<TruthFeedback>(loop->plant_);
  loop->motion_ = std::make_unique<RotorFlight>(scenario, loop->plant_, *loop->truth_feedback_);
  loop->Begin();
  return loop;
}

std::unique_ptr<ClosedLoop> ClosedLoop::EstimatorFedFlight(const Scenario& scenario,
                                                            RunRecorder* recorder,
                                                            SensorTaps taps) {
  std::unique_ptr<ClosedLoop> loop(new ClosedLoop(scenario, "estimator_fed_flight", recorder));
  loop->PlaceAtStart();
  loop->AttachEstimation(std::move(taps));
  loop->motion_ =
      std::make_unique<RotorFlight>(scenario, loop->plant_, loop->estimation_->feedback());
  loop->Begin();
  return loop;
}

std::unique_ptr<ClosedLoop> ClosedLoop::HandheldPathRun(const Scenario& scenario,
                                                        RunRecorder* recorder,
                                                        SensorTaps taps) {
  std::unique_ptr<ClosedLoop> loop(new ClosedLoop(scenario, "handheld_path", recorder));
  loop->motion_ = std::make_unique<CarriedPath>(scenario.reference.handheld, loop->plant_);
  if (scenario.control.feedback == "estimate") loop->AttachEstimation(std::move(taps));
  loop->Begin();
  return loop;
}

std::unique_ptr<ClosedLoop> ClosedLoop::ForScenario(const Scenario& scenario,
                                                    RunRecorder* recorder, SensorTaps taps) {
  if (scenario.reference.kind == "handheld") {
    return HandheldPathRun(scenario, recorder, std::move(taps));
  }
  if (scenario.control.feedback == "estimate") {
    return EstimatorFedFlight(scenario, recorder, std::move(taps));
  }
  return TruthFedFlight(scenario, recorder);
}

std::unique_ptr<ClosedLoop> ClosedLoop::TruthFedSensorFlight(const Scenario& scenario,
                                                             RunRecorder* recorder,
                                                             SensorTaps taps) {
  std::unique_ptr<ClosedLoop> loop(
      new ClosedLoop(scenario, "truth_fed_sensor_flight", recorder));
  loop->PlaceAtStart();
  loop->AttachSensing(std::move(taps));
  loop->truth_feedback_ = std::make_unique<TruthFeedback>(loop->plant_);
  loop->motion_ = std::make_unique<RotorFlight>(scenario, loop->plant_, *loop->truth_feedback_);
  loop->Begin();
  return loop;
}

std::unique_ptr<ClosedLoop> ClosedLoop::HandheldSensorPath(const Scenario& scenario,
                                                           RunRecorder* recorder,
                                                           SensorTaps taps) {
  std::unique_ptr<ClosedLoop> loop(new ClosedLoop(scenario, "handheld_sensor_path", recorder));
  loop->motion_ = std::make_unique<CarriedPath>(scenario.reference.handheld, loop->plant_);
  loop->AttachSensing(std::move(taps));
  loop->Begin();
  return loop;
}

std::unique_ptr<ClosedLoop> ClosedLoop::ForRecording(const Scenario& scenario,
                                                     RunRecorder* recorder, SensorTaps taps) {
  if (scenario.control.feedback == "estimate") {
    return ForScenario(scenario, recorder, std::move(taps));
  }
  if (scenario.reference.kind == "handheld") {
    return HandheldSensorPath(scenario, recorder, std::move(taps));
  }
  return TruthFedSensorFlight(scenario, recorder, std::move(taps));
}

void ClosedLoop::PlaceAtStart() {
  const WorldConfig& world = scenario_.world;
  plant_.Reset(world.start_p_WB,
               so3::FromRollPitchYaw(0.0, 0.0, world.start_yaw_deg * M_PI / 180.0));
}

void ClosedLoop::AttachEstimation(SensorTaps taps) {
  auto estimation = std::make_unique<OnboardEstimation>(scenario_, plant_, std::move(taps));
  scenario_.estimator = estimation->config();  // the configuration that runs is the one recorded
  estimation_ = estimation.get();
  sensors_ = std::move(estimation);
}

void ClosedLoop::AttachSensing(SensorTaps taps) {
  sensors_ = std::make_unique<OnboardSensing>(scenario_, plant_, std::move(taps));
  scenario_.estimator.filter.extrinsics = sensors_->mounting();
}

void ClosedLoop::Begin() {
  last_position_ = plant_.Truth().p_WB;
  if (sensors_) sensors_->SenseAt(clock_.now_ns(), timing_, summary_, recorder_);
  ControlAndRecord();
  timing_ = LoopTiming{};  // Run() is timed; the start (and its first render) is not
}

void ClosedLoop::ObserveFrames(FrameObserver observer) {
  if (estimation_) estimation_->ObserveFrames(std::move(observer));
}

void ClosedLoop::ObserveDepth(DepthObserver observer) {
  if (estimation_) estimation_->ObserveDepth(std::move(observer));
}

const std::vector<FrameRecord>& ClosedLoop::frames() const {
  static const std::vector<FrameRecord> kNone;
  return estimation_ ? estimation_->frames() : kNone;
}

const Estimator* ClosedLoop::estimator() const {
  return estimation_ ? &estimation_->estimator() : nullptr;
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
  out << motion_->PlantWiring(r);
  out << (sensors_ ? sensors_->Wiring(scenario_)
                   : std::string("  2. sensors    none in this variant\n"));
  out << motion_->ControlWiring(scenario_);
  out << "  4. recorder   " << r.control_hz << " Hz  "
      << (recorder_ ? recorder_->directory() : std::string("(not recording)")) << "\n";
  return out.str();
}

void ClosedLoop::ControlAndRecord() {
  const TimeNs t = clock_.now_ns();
  if (!control_schedule_.FiresAt(t)) return;

  // 3. Control: reads only the feedback.
  const WallClock::time_point control_start = WallClock::now();
  motion_->Control(t);
  timing_.control_s += SecondsSince(control_start);

  // 4. Record and summarise.
  const TruthState& truth = plant_.Truth();
  ++summary_.samples;
  const Eigen::Vector3d rpy = so3::ToRollPitchYaw(truth.q_WB);
  summary_.max_abs_roll_rad = std::max(summary_.max_abs_roll_rad, std::fabs(rpy.x()));
  summary_.max_abs_pitch_rad = std::max(summary_.max_abs_pitch_rad, std::fabs(rpy.y()));
  summary_.path_length_m += (truth.p_WB - last_position_).norm();
  last_position_ = truth.p_WB;
  if (recorder_) recorder_->RecordTruth(truth);
  if (estimation_) estimation_->Record(truth, summary_, recorder_);
  motion_->Record(t, truth, summary_, recorder_);
}

void ClosedLoop::Step() {
  // 1. Motion: the command computed at the last control tick is applied from this tick on.
  const WallClock::time_point physics_start = WallClock::now();
  motion_->Advance(clock_.now_ns(), clock_.period_ns());
  clock_.Advance();
  DVE_DEMAND(plant_.time_ns() == clock_.now_ns());
  timing_.physics_s += SecondsSince(physics_start);

  // 2. Sensors into the estimator (or the taps).
  if (sensors_) sensors_->SenseAt(clock_.now_ns(), timing_, summary_, recorder_);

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
  if (estimation_) {
    const filter::Divergence& d = estimation_->estimator().divergence();
    if (d.diverged) return StopEarly(EarlyStop::kDiverged, d.reason);
    if (outcome.lost_error_m > 0.0 && control_schedule_.FiresAt(clock_.now_ns())) {
      const double error = estimation_->PositionError(plant_.Truth());
      if (error > outcome.lost_error_m) {
        char reason[128];
        std::snprintf(reason, sizeof reason, "position error %.3f m > lost_error_m %.3f m",
                      error, outcome.lost_error_m);
        return StopEarly(EarlyStop::kLost, reason);
      }
    }
  }
  if (outcome.detect_crashes && motion_->flies()) {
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
  motion_->Summarise(summary_);
  if (estimation_) estimation_->Summarise(summary_);
  return summary_;
}

}  // namespace dve
