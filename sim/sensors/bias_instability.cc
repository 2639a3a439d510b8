#include "sim/sensors/bias_instability.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/sensors/ziggurat_normal.h"

namespace dve {
namespace {

/// Minimum over tau of ImuAllanVariance, on a grid of 100 points a decade from 1 ms to 1e6 s
/// (the minimum is flat: the grid's step changes it by far less than the test's 20 %).
double MinimumAllanVariance(double noise_density, double random_walk,
                            double instability_variance) {
  double minimum = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 900; ++i) {
    const double tau = std::pow(10.0, -3.0 + i / 100.0);
    minimum = std::min(minimum,
                       ImuAllanVariance(noise_density, random_walk, instability_variance, tau));
  }
  return minimum;
}

}  // namespace

double GaussMarkovAllanVariance(double tau_c_s, double tau_s) {
  const double x = tau_s / tau_c_s;
  if (x < 1e-3) return 2.0 * x / 3.0;  // the series' first term: the bracket cancels to x^3
  return (2.0 * x - 3.0 + 4.0 * std::exp(-x) - std::exp(-2.0 * x)) / (x * x);
}

double ImuAllanVariance(double noise_density, double random_walk, double instability_variance,
                        double tau_s) {
  double flicker = 0.0;
  for (const double tau_c : BiasInstability::kTimeConstants_s) {
    flicker += GaussMarkovAllanVariance(tau_c, tau_s);
  }
  return noise_density * noise_density / tau_s + random_walk * random_walk * tau_s / 3.0 +
         instability_variance * flicker;
}

double BiasInstability::FloorWithoutFlicker(double noise_density, double random_walk) {
  return std::sqrt(2.0 * noise_density * random_walk / std::sqrt(3.0));
}

BiasInstability::BiasInstability(double stability, double noise_density, double random_walk,
                                 double dt_s, RandomStream stream)
    : stream_(std::move(stream)) {
  if (stability <= 0.0) return;
  const double target = stability * stability;
  const double floor = FloorWithoutFlicker(noise_density, random_walk);
  if (!(floor < stability)) {
    throw std::invalid_argument(
        "bias instability " + std::to_string(stability) +
        " is not above the Allan minimum that the white noise and random walk already give (" +
        std::to_string(floor) + ")");
  }
  // The minimum grows with the variance, from `floor` at 0 past `target` at target / 0.1 (the
  // flicker terms sum to more than 0.1 everywhere near the minimum): bisection.
  double lo = 0.0, hi = target / 0.1;
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-12 * hi; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (MinimumAllanVariance(noise_density, random_walk, mid) < target ? lo : hi) = mid;
  }
  component_variance_ = 0.5 * (lo + hi);
  const double sigma = std::sqrt(component_variance_);
  for (std::size_t i = 0; i < kTimeConstants_s.size(); ++i) {
    decay_[i] = std::exp(-dt_s / kTimeConstants_s[i]);
    innovation_[i] = sigma * std::sqrt(1.0 - decay_[i] * decay_[i]);
    for (int axis = 0; axis < 3; ++axis) state_[i][axis] = sigma * ZigguratNormal(stream_);
  }
}

Eigen::Vector3d BiasInstability::Next() {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  if (component_variance_ == 0.0) return bias;
  for (std::size_t i = 0; i < kTimeConstants_s.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      state_[i][axis] = decay_[i] * state_[i][axis] + innovation_[i] * ZigguratNormal(stream_);
    }
    bias += state_[i];
  }
  return bias;
}

}  // namespace dve
