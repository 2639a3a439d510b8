#include "sim/loop/closed_loop.h"

#include <cmath>
#include <sstream>

#include "estimator/core/assert.h"
#include "estimator/core/so3.h"
#include "sim/loop/vehicle_geometry.h"

namespace dve {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

std::vector<std::string> ModelFiles(const WorldConfig& world) {
  return {ResolveRepositoryPath(world.model), ResolveRepositoryPath(world.vehicle)};
}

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

}  // namespace

StateEstimate TruthFeedback::Current() const {
  const TruthState& truth = plant_.Truth();
  StateEstimate x;
  x.t = truth.t;
  x.status = EstimatorStatus::kTracking;
  x.p_WB = truth.p_WB;
  x.q_WB = truth.q_WB;
  x.v_WB_W = truth.v_WB_W;
  x.covariance.setZero();
  return x;
}

ClosedLoop::ClosedLoop(const Scenario& scenario, std::string variant, RunRecorder* recorder)
    : scenario_(scenario),
      variant_(std::move(variant)),
      recorder_(recorder),
      plant_(Plant::Load(ModelFiles(scenario.world), scenario.rates.physics_period_ns())),
      clock_(scenario.rates.physics_period_ns()),
      control_schedule_("control", scenario.rates.control_period_ns()),
      end_ns_(SecondsToNs(scenario.duration_s)) {}

std::unique_ptr<ClosedLoop> ClosedLoop::TruthFedFlight(const Scenario& scenario,
                                                       RunRecorder* recorder) {
  std::unique_ptr<ClosedLoop> loop(new ClosedLoop(scenario, "truth_fed_flight", recorder));
  const WorldConfig& world = scenario.world;
  loop->plant_.Reset(world.start_p_WB,
                     so3::FromRollPitchYaw(0.0, 0.0, world.start_yaw_deg * kDegToRad));
  loop->reference_.emplace(MakeFlightReference(scenario.reference, world.start_p_WB));
  loop->feedback_ = std::make_unique<TruthFeedback>(loop->plant_);
  loop->position_controller_ = std::make_unique<PositionController>(
      scenario.control.mpc, ToSeconds(scenario.rates.control_period_ns()));
  loop->attitude_controller_ = std::make_unique<AttitudeController>(
      scenario.control.attitude, VehicleGeometry(loop->plant_));
  loop->rotor_thrusts_N_ = loop->plant_.rotors().thrust_N();
  loop->last_position_ = loop->plant_.Truth().p_WB;
  loop->ControlAndRecord();  // the first command exists before the first tick
  loop->held_command_ = loop->pending_command_;
  return loop;
}

std::unique_ptr<ClosedLoop> ClosedLoop::HandheldPathRun(const Scenario& scenario,
                                                        RunRecorder* recorder) {
  std::unique_ptr<ClosedLoop> loop(new ClosedLoop(scenario, "handheld_path", recorder));
  loop->path_.emplace(scenario.reference.handheld);
  const KinematicSample start = loop->path_->At(0.0);
  loop->plant_.Reset(start.p_WB, start.q_WB);
  loop->last_position_ = start.p_WB;
  loop->ControlAndRecord();
  return loop;
}

std::unique_ptr<ClosedLoop> ClosedLoop::ForScenario(const Scenario& scenario,
                                                    RunRecorder* recorder) {
  if (scenario.reference.kind == "handheld") return HandheldPathRun(scenario, recorder);
  return TruthFedFlight(scenario, recorder);  // control.feedback "truth" is the only choice yet
}

std::string ClosedLoop::Wiring() const {
  std::ostringstream out;
  const RatesConfig& r = scenario_.rates;
  out << "run " << scenario_.name << " (" << variant_ << "), seed " << scenario_.seed << ", "
      << scenario_.duration_s << " s\n";
  out << "  frames: W world z-up, B body x-fwd y-left z-up (MuJoCo body 'vehicle'), "
         "truth at B and at site 'imu'\n";
  out << "  models: ";
  out << scenario_.world.model << " + " << scenario_.world.vehicle << " ";
  out << "(" << plant_.MassKg() << " kg, " << plant_.RotorCount() << " rotors)\n";
  if (path_) {
    out << "  1. plant      " << r.physics_hz << " Hz  kinematic: body placed on the hand-held "
        << "path (" << path_->duration_s() << " s), truth from its analytic derivatives\n";
    out << "  2. sensors    none in this variant\n";
    out << "  3. control    none (carried by hand)\n";
  } else {
    out << "  1. plant      " << r.physics_hz << " Hz  attitude loop (true attitude and rates) "
        << "+ mixer -> rotor lag -> MuJoCo step; command held from the last control tick ("
        << kCommandDelayTicks << " tick delay)\n";
    out << "  2. sensors    none in this variant\n";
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
  if (position_controller_) {
    pending_command_ = position_controller_->Update(t_s, feedback_->Current(), *reference_);
    reference_point = reference_->At(t_s);
  }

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
  if (recorder_) {
    recorder_->RecordTruth(truth);
    if (position_controller_) {
      recorder_->RecordFlight(t, reference_point, pending_command_, position_controller_->trace(),
                              rotor_thrusts_N_);
    }
  }
}

void ClosedLoop::Step() {
  // 1. Plant: the command computed at the last control tick is applied from this tick on.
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

  // 2. Sensors: none in the truth-fed and hand-held variants.

  // 3 and 4.
  ControlAndRecord();
}

void ClosedLoop::Run() {
  while (clock_.now_ns() < end_ns_) Step();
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
  return summary_;
}

}  // namespace dve
