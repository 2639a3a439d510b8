#include "sim/physics/rotor_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dve {

RotorModel::RotorModel(int count, const RotorParameters& parameters)
    : parameters_(parameters),
      thrust_N_(Eigen::VectorXd::Zero(count)),
      command_N_(Eigen::VectorXd::Zero(count)) {
  if (count < 1) throw std::invalid_argument("RotorModel: need at least one rotor");
  if (!(parameters.max_thrust_N > 0.0) || !(parameters.time_constant_up_s > 0.0) ||
      !(parameters.time_constant_down_s > 0.0)) {
    throw std::invalid_argument("RotorModel: max thrust and time constants must be > 0");
  }
}

Eigen::VectorXd RotorModel::Clamped(const Eigen::VectorXd& value_N) const {
  if (value_N.size() != count()) {
    throw std::invalid_argument("RotorModel: got " + std::to_string(value_N.size()) +
                                " rotor values for " + std::to_string(count()) + " rotors");
  }
  if (!value_N.allFinite()) throw std::invalid_argument("RotorModel: non-finite rotor value");
  return value_N.cwiseMax(0.0).cwiseMin(parameters_.max_thrust_N);
}

void RotorModel::SetCommands(const Eigen::VectorXd& command_N) { command_N_ = Clamped(command_N); }

void RotorModel::Reset(const Eigen::VectorXd& thrust_N) {
  command_N_ = Clamped(thrust_N);
  thrust_N_ = command_N_;
}

void RotorModel::Advance(double dt_s) {
  for (int i = 0; i < count(); ++i) {
    const double tau = command_N_[i] > thrust_N_[i] ? parameters_.time_constant_up_s
                                                    : parameters_.time_constant_down_s;
    thrust_N_[i] = command_N_[i] + (thrust_N_[i] - command_N_[i]) * std::exp(-dt_s / tau);
  }
}

}  // namespace dve
