#pragma once

#include <array>

/// The in-run bias instability of an IMU axis as flicker (1/f) noise: the sum of first-order
/// Gauss-Markov processes of equal variance with correlation times half a decade apart, whose
/// spectra add up to 1/f between the shortest and the longest. One model for the simulated IMU
/// (sim/sensors/bias_instability.h) and for the scenario's check of its spec
/// (sim/scenario/scenario_config.cc).
namespace dve {

/// The correlation times of the Gauss-Markov components [s].
inline constexpr std::array<double, 5> kFlickerTimeConstants_s = {
    1.0, 3.1622776601683795, 10.0, 31.622776601683795, 100.0};

/// Allan variance [unit^2] at cluster time tau [s] of a first-order Gauss-Markov process of
/// unit variance and correlation time tau_c [s] (autocorrelation exp(-|t| / tau_c)):
/// (tau_c / tau)^2 (2 tau / tau_c - 3 + 4 exp(-tau / tau_c) - exp(-2 tau / tau_c)).
double GaussMarkovAllanVariance(double tau_c_s, double tau_s);

/// Allan variance of an IMU axis in the Kalibr model plus bias instability: white noise of
/// density N, a bias random walk K and flicker of component variance `instability_variance`:
/// N^2 / tau + K^2 tau / 3 + instability_variance * sum of the Gauss-Markov terms.
double ImuAllanVariance(double noise_density, double random_walk, double instability_variance,
                        double tau_s);

/// The minimum over tau of ImuAllanVariance without flicker: the floor that white noise and
/// random walk give on their own, sqrt(2 N K / sqrt(3)) at sqrt(3) N / K.
double AllanFloorWithoutFlicker(double noise_density, double random_walk);

/// The component variance [unit^2] that puts the minimum of the axis's Allan deviation (white
/// noise, random walk and flicker together) at `stability`, the datasheet's in-run bias
/// stability; 0 for a stability of 0. Throws std::invalid_argument when `stability` is not
/// above AllanFloorWithoutFlicker (no flicker could lower the floor).
double FlickerComponentVariance(double stability, double noise_density, double random_walk);

}  // namespace dve
