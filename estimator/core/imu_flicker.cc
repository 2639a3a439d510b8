#include "estimator/core/imu_flicker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dve {
namespace {

/// Minimum over tau of ImuAllanVariance, on a grid of 100 points a decade from 1 ms to 1e6 s
/// (the minimum is flat: the grid's step changes it by far less than the tests' 20 %).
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
  for (const double tau_c : kFlickerTimeConstants_s) {
    flicker += GaussMarkovAllanVariance(tau_c, tau_s);
  }
  return noise_density * noise_density / tau_s + random_walk * random_walk * tau_s / 3.0 +
         instability_variance * flicker;
}

double AllanFloorWithoutFlicker(double noise_density, double random_walk) {
  return std::sqrt(2.0 * noise_density * random_walk / std::sqrt(3.0));
}

double FlickerComponentVariance(double stability, double noise_density, double random_walk) {
  if (stability <= 0.0) return 0.0;
  const double floor = AllanFloorWithoutFlicker(noise_density, random_walk);
  if (!(floor < stability)) {
    throw std::invalid_argument(
        "bias instability " + std::to_string(stability) +
        " is not above the Allan minimum that the white noise and random walk already give (" +
        std::to_string(floor) + ")");
  }
  // The minimum grows with the variance, from `floor` at 0 past `target` at target / 0.1 (the
  // flicker terms sum to more than 0.1 everywhere near the minimum): bisection.
  const double target = stability * stability;
  double lo = 0.0, hi = target / 0.1;
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-12 * hi; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (MinimumAllanVariance(noise_density, random_walk, mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace dve
