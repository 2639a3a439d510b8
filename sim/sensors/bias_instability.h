#pragma once

#include <array>

#include <Eigen/Core>

#include "sim/random/random_stream.h"

/// The in-run bias instability of an IMU axis triad: flicker (1/f) noise, the flat floor of the
/// Allan deviation that datasheets quote as "in-run bias stability". A random walk alone has no
/// floor: its Allan deviation only rises.
namespace dve {

/// Allan variance [unit^2] at cluster time tau [s] of a first-order Gauss-Markov process of
/// unit variance and correlation time tau_c [s] (autocorrelation exp(-|t| / tau_c)):
/// (tau_c / tau)^2 (2 tau / tau_c - 3 + 4 exp(-tau / tau_c) - exp(-2 tau / tau_c)).
double GaussMarkovAllanVariance(double tau_c_s, double tau_s);

/// Allan variance of an IMU axis in the Kalibr model plus bias instability: white noise of
/// density N, a bias random walk K and flicker of component variance `instability_variance`
/// (BiasInstability): N^2 / tau + K^2 tau / 3 + instability_variance * sum of the
/// Gauss-Markov terms.
double ImuAllanVariance(double noise_density, double random_walk, double instability_variance,
                        double tau_s);

/// Flicker noise as the sum of first-order Gauss-Markov processes with correlation times one
/// half-decade apart (kTimeConstants_s), of equal variance: their spectra add up to 1/f between
/// the shortest and the longest. The variance is solved at construction so that the Allan
/// deviation of the whole axis (white noise, random walk and flicker together) has its minimum
/// at `stability`, the datasheet's figure. Each process starts in its stationary distribution.
class BiasInstability {
 public:
  static constexpr std::array<double, 5> kTimeConstants_s = {1.0, 3.1622776601683795, 10.0,
                                                             31.622776601683795, 100.0};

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

  /// The minimum over tau of ImuAllanVariance without flicker, and where it lies: the floor
  /// white noise and random walk give on their own, sqrt(2 N K / sqrt(3)) at sqrt(3) N / K.
  static double FloorWithoutFlicker(double noise_density, double random_walk);

 private:
  double component_variance_ = 0.0;
  std::array<double, kTimeConstants_s.size()> decay_{};       ///< exp(-dt / tau_c)
  std::array<double, kTimeConstants_s.size()> innovation_{};  ///< sigma sqrt(1 - decay^2)
  std::array<Eigen::Vector3d, kTimeConstants_s.size()> state_{};
  RandomStream stream_;
};

}  // namespace dve
