#include "sim/loop/motion_stage.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/loop/vehicle_geometry.h"

namespace dve {
namespace {

constexpr int kCommandDelayTicks = 1;  // a command is applied from the tick after it is computed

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

RotorFlight::RotorFlight(const Scenario& scenario, Plant& plant, const StateFeedback& feedback)
    : plant_(plant),
      feedback_(feedback),
      reference_(MakeFlightReference(scenario.reference, scenario.world.start_p_WB)),
      position_controller_(scenario.control.mpc, ToSeconds(scenario.rates.control_period_ns())),
      attitude_controller_(scenario.control.attitude, VehicleGeometry(plant)),
      rotor_thrusts_N_(plant.rotors().thrust_N()) {}

void RotorFlight::Advance(TimeNs, TimeNs period) {
  const TruthState& truth = plant_.Truth();
  const MixerResult mixed =
      attitude_controller_.Update(pending_command_, truth.q_WB, truth.w_WB_B, ToSeconds(period));
  rotor_thrusts_N_ = mixed.thrusts_N;
  plant_.SetRotorCommands(mixed.thrusts_N);
  plant_.Step();
}

void RotorFlight::Control(TimeNs t) {
  const double t_s = ToSeconds(t);
  pending_command_ = position_controller_.Update(t_s, feedback_.Current(), reference_);
  reference_point_ = reference_.At(t_s);
}

void RotorFlight::Record(TimeNs t, const TruthState& truth, LoopSummary& summary,
                         RunRecorder* recorder) {
  const double error = (truth.p_WB - reference_point_.p_W).norm();
  squared_error_sum_ += error * error;
  summary.tracking_max_m = std::max(summary.tracking_max_m, error);
  if (recorder) {
    recorder->RecordFlight(t, reference_point_, pending_command_, position_controller_.trace(),
                           rotor_thrusts_N_);
  }
}

void RotorFlight::Summarise(LoopSummary& summary) const {
  summary.tracking_rms_m =
      summary.samples > 0 ? std::sqrt(squared_error_sum_ / static_cast<double>(summary.samples))
                          : 0.0;
  summary.controller = position_controller_.report();
  summary.mixer_saturated_ticks = attitude_controller_.saturated_ticks();
}

std::string RotorFlight::PlantWiring(const RatesConfig& rates) const {
  std::ostringstream out;
  out << "  1. plant      " << rates.physics_hz << " Hz  attitude loop (true attitude and rates) "
      << "+ mixer -> rotor lag -> MuJoCo step; command held from the last control tick ("
      << kCommandDelayTicks << " tick delay)\n";
  return out.str();
}

std::string RotorFlight::ControlWiring(const Scenario& scenario) const {
  std::ostringstream out;
  out << "  3. control    " << scenario.rates.control_hz << " Hz  linear MPC ("
      << scenario.control.mpc.horizon_steps << " x " << scenario.control.mpc.prediction_step_s
      << " s, ALGLIB QuickQP, LQR fallback) on " << feedback_.Describe() << "; reference "
      << scenario.reference.kind << " (" << reference_.end_time_s() << " s)\n";
  return out.str();
}

CarriedPath::CarriedPath(const HandheldPathConfig& path, Plant& plant)
    : plant_(plant), path_(path) {
  const KinematicSample start = path_.At(0.0);
  plant_.Reset(start.p_WB, start.q_WB);
}

void CarriedPath::Advance(TimeNs t, TimeNs period) {
  plant_.StepKinematic(ToKinematicState(path_.At(ToSeconds(t + period))));
}

std::string CarriedPath::PlantWiring(const RatesConfig& rates) const {
  std::ostringstream out;
  out << "  1. plant      " << rates.physics_hz << " Hz  kinematic: body placed on the hand-held "
      << "path (" << path_.duration_s() << " s), truth from its analytic derivatives\n";
  return out.str();
}

std::string CarriedPath::ControlWiring(const Scenario&) const {
  return "  3. control    none (carried by hand)\n";
}

}  // namespace dve
