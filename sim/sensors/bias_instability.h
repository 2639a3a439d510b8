#pragma once

#include <array>

#include <Eigen/Core>

#include "estimator/core/imu_flicker.h"
#include "sim/random/random_stream.h"

/// The in-run bias instability of an IMU axis triad: flicker (1/f) noise, the flat floor of the
/// Allan deviation that datasheets quote as "in-run bias stability". A random walk alone has no
/// floor: its Allan deviation only rises.
namespace dve {

/// Flicker noise as the sum of first-order Gauss-Markov processes (estimator/core/imu_flicker.h,
/// kFlickerTimeConstants_s) of equal variance. The variance is solved at construction so that
/// the Allan deviation of the whole axis (white noise, random walk and flicker together) has its
/// minimum at `stability`, the datasheet's figure. Each process starts in its stationary
/// distribution.
class BiasInstability {
 public:
  /// `stability`: the Allan floor [rad/s or m/s^2], 0 for none; `noise_density` and
  /// `random_walk`: the axis's white noise and bias random walk (Kalibr units); `dt_s`: the
  /// sample interval. Throws std::invalid_argument when `stability` is below the minimum that
  /// the white noise and random walk already give (no flicker could lower it).
  BiasInstability(double stability, double noise_density, double random_walk, double dt_s,
                  RandomStream stream);

  /// The flicker bias of the next sample, per axis.
  Eigen::Vector3d Next();

  /// Variance of each Gauss-Markov component [unit^2] (0 without instability).
  double component_variance() const { return component_variance_; }

 private:
  static constexpr std::size_t kComponents = kFlickerTimeConstants_s.size();
  double component_variance_ = 0.0;
  std::array<double, kComponents> decay_{};       ///< exp(-dt / tau_c)
  std::array<double, kComponents> innovation_{};  ///< sigma sqrt(1 - decay^2)
  std::array<Eigen::Vector3d, kComponents> state_{};
  RandomStream stream_;
};

}  // namespace dve
