#pragma once

#include <string>

#include <Eigen/Core>

#include "sim/control/attitude_controller.h"
#include "sim/control/flight_reference.h"
#include "sim/control/handheld_path.h"
#include "sim/control/position_controller.h"
#include "sim/loop/clock.h"
#include "sim/loop/loop_summary.h"
#include "sim/loop/run_recorder.h"
#include "sim/loop/state_feedback.h"
#include "sim/physics/plant.h"
#include "sim/scenario/scenario_config.h"

namespace dve {

/// Stages 1 and 3 of the closed loop: how the vehicle moves. A flight moves by its rotors,
/// commanded by the position controller through the attitude loop; a sensor unit carried by
/// hand is placed on its path and has no controller.
class MotionStage {
 public:
  virtual ~MotionStage() = default;
  /// Stage 1: moves the plant through the physics tick that starts at `t`.
  virtual void Advance(TimeNs t, TimeNs period) = 0;
  /// Stage 3, at a control tick.
  virtual void Control(TimeNs t) = 0;
  /// Stage 4, at a control tick after Control: tracking error into `summary`, the flight's
  /// reference and commands into `recorder` (when there is one).
  virtual void Record(TimeNs t, const TruthState& truth, LoopSummary& summary,
                      RunRecorder* recorder) = 0;
  /// Controller figures into `summary` (its `samples` already counted).
  virtual void Summarise(LoopSummary& summary) const = 0;
  /// True when the plant is flown (by its rotors), false when it is carried.
  virtual bool flies() const = 0;
  /// Stage 1's and stage 3's lines of ClosedLoop::Wiring.
  virtual std::string PlantWiring(const RatesConfig& rates) const = 0;
  virtual std::string ControlWiring(const Scenario& scenario) const = 0;
};

/// The MPC and the attitude loop flying the plant on `feedback` along scenario.reference,
/// which starts at world.start_p_WB (where the plant should be). The plant and the feedback
/// must outlive this.
class RotorFlight : public MotionStage {
 public:
  RotorFlight(const Scenario& scenario, Plant& plant, const StateFeedback& feedback);

  void Advance(TimeNs t, TimeNs period) override;
  void Control(TimeNs t) override;
  void Record(TimeNs t, const TruthState& truth, LoopSummary& summary,
              RunRecorder* recorder) override;
  void Summarise(LoopSummary& summary) const override;
  bool flies() const override { return true; }
  std::string PlantWiring(const RatesConfig& rates) const override;
  std::string ControlWiring(const Scenario& scenario) const override;

 private:
  Plant& plant_;
  const StateFeedback& feedback_;
  FlightReference reference_;
  PositionController position_controller_;
  AttitudeController attitude_controller_;
  // Computed at the last control tick, applied from the next tick on.
  AttitudeCommand pending_command_;
  FlightReferencePoint reference_point_;  // of the last control tick
  Eigen::VectorXd rotor_thrusts_N_;       // what the attitude loop asked of the rotors last tick
  double squared_error_sum_ = 0.0;  // tracking error, summed over control ticks [m^2]
};

/// The sensor unit carried along reference.handheld: the plant placed kinematically on the
/// path, with truth from its analytic derivatives. Starts by placing the plant at the path's
/// start. No controller.
class CarriedPath : public MotionStage {
 public:
  CarriedPath(const HandheldPathConfig& path, Plant& plant);

  void Advance(TimeNs t, TimeNs period) override;
  void Control(TimeNs) override {}
  void Record(TimeNs, const TruthState&, LoopSummary&, RunRecorder*) override {}
  void Summarise(LoopSummary&) const override {}
  bool flies() const override { return false; }
  std::string PlantWiring(const RatesConfig& rates) const override;
  std::string ControlWiring(const Scenario&) const override;

 private:
  Plant& plant_;
  HandheldPath path_;
};

}  // namespace dve
