#pragma once

#include <Eigen/Core>

/// Thrust dynamics of a set of rotors: each rotor's thrust follows its command through a
/// first-order lag, with separate time constants for rising and falling thrust (as RotorS's
/// motor model filters rotor speed), and commands are clamped to [0, max_thrust_N]. The lag is
/// integrated exactly for a command held over a tick, so the result does not depend on the
/// tick length beyond the hold. The reaction torque is not modelled here: the MJCF actuator's
/// gear (0 0 1 0 0 +-c_m) applies it with the thrust.
namespace dve {

struct RotorParameters {
  double max_thrust_N = 13.9;           ///< upper command limit [N]
  double time_constant_up_s = 0.0182;   ///< lag while thrust rises [s]
  double time_constant_down_s = 0.0182; ///< lag while thrust falls [s]
};

class RotorModel {
 public:
  /// `count` identical rotors, all at zero thrust and zero command.
  RotorModel(int count, const RotorParameters& parameters);

  int count() const { return static_cast<int>(thrust_N_.size()); }
  const RotorParameters& parameters() const { return parameters_; }

  /// Sets the commanded thrust of every rotor [N]; values outside [0, max] are clamped, and a
  /// non-finite value or a wrong size throws std::invalid_argument.
  void SetCommands(const Eigen::VectorXd& command_N);
  /// Sets both thrust and command [N] (clamped), e.g. to start in hover with no transient.
  void Reset(const Eigen::VectorXd& thrust_N);
  /// Advances every rotor's thrust by `dt_s` under the held command.
  void Advance(double dt_s);

  const Eigen::VectorXd& thrust_N() const { return thrust_N_; }    ///< present thrust [N]
  const Eigen::VectorXd& command_N() const { return command_N_; }  ///< clamped command [N]

 private:
  Eigen::VectorXd Clamped(const Eigen::VectorXd& value_N) const;

  RotorParameters parameters_;
  Eigen::VectorXd thrust_N_;
  Eigen::VectorXd command_N_;
};

}  // namespace dve
