#include "sim/sensors/allan_deviation.h"

#include <cmath>
#include <stdexcept>

#include "estimator/core/assert.h"

namespace dve {

namespace {

// theta[k] = dt * sum of the first k samples; long double keeps the second differences of
// large partial sums exact enough over a multi-hour log.
std::vector<long double> Integrate(const std::vector<double>& samples, double dt_s) {
  std::vector<long double> theta(samples.size() + 1, 0.0L);
  for (std::size_t k = 0; k < samples.size(); ++k) theta[k + 1] = theta[k] + samples[k] * dt_s;
  return theta;
}

double AdevFromIntegral(const std::vector<long double>& theta, double dt_s, long m) {
  const long n = static_cast<long>(theta.size()) - 1;
  DVE_DEMAND(m >= 1 && 2 * m < n);
  long double sum = 0.0L;
  for (long k = 0; k + 2 * m <= n; ++k) {
    const long double d = theta[k + 2 * m] - 2.0L * theta[k + m] + theta[k];
    sum += d * d;
  }
  const double tau = m * dt_s;
  const long terms = n - 2 * m + 1;
  return std::sqrt(static_cast<double>(sum / (2.0L * tau * tau * terms)));
}

}  // namespace

double OverlappingAllanDeviation(const std::vector<double>& samples, double dt_s, long m) {
  return AdevFromIntegral(Integrate(samples, dt_s), dt_s, m);
}

std::vector<AllanPoint> AllanDeviationCurve(const std::vector<double>& samples, double dt_s,
                                            int per_decade) {
  DVE_DEMAND(per_decade >= 1);
  const std::vector<long double> theta = Integrate(samples, dt_s);
  std::vector<AllanPoint> curve;
  const long n = static_cast<long>(samples.size());
  long last_m = 0;
  for (int i = 0;; ++i) {
    const long m = std::lround(std::pow(10.0, double(i) / per_decade));
    if (9 * m > n) break;
    if (m == last_m) continue;
    last_m = m;
    curve.push_back({m * dt_s, AdevFromIntegral(theta, dt_s, m)});
  }
  return curve;
}

double FitAllanSlope(const std::vector<AllanPoint>& curve, double tau_lo, double tau_hi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int count = 0;
  for (const AllanPoint& p : curve) {
    if (p.tau_s < tau_lo || p.tau_s > tau_hi) continue;
    const double x = std::log(p.tau_s);
    const double y = std::log(p.adev);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++count;
  }
  DVE_DEMAND(count >= 2);
  return (count * sxy - sx * sy) / (count * sxx - sx * sx);
}

double ReadAllanLine(const std::vector<AllanPoint>& curve, double tau_lo, double tau_hi,
                     double slope, double tau_read) {
  double offset = 0.0;
  int count = 0;
  for (const AllanPoint& p : curve) {
    if (p.tau_s < tau_lo || p.tau_s > tau_hi) continue;
    offset += std::log(p.adev) - slope * std::log(p.tau_s);
    ++count;
  }
  DVE_DEMAND(count >= 1);
  return std::exp(offset / count + slope * std::log(tau_read));
}

std::vector<AllanPoint> RemoveWhiteNoise(const std::vector<AllanPoint>& curve,
                                         double white_density) {
  return RemoveVariance(curve, [white_density](double tau_s) {
    return white_density * white_density / tau_s;
  });
}

std::vector<AllanPoint> RemoveVariance(const std::vector<AllanPoint>& curve,
                                       const std::function<double(double tau_s)>& variance) {
  std::vector<AllanPoint> rest;
  for (const AllanPoint& p : curve) {
    const double left = p.adev * p.adev - variance(p.tau_s);
    if (left > 0.0) rest.push_back({p.tau_s, std::sqrt(left)});
  }
  return rest;
}

std::vector<AllanPoint> PoolAllanCurves(const std::vector<std::vector<AllanPoint>>& curves) {
  DVE_DEMAND(!curves.empty());
  std::vector<AllanPoint> pooled = curves.front();
  for (AllanPoint& p : pooled) p.adev = 0.0;
  for (const auto& curve : curves) {
    DVE_DEMAND(curve.size() == pooled.size());
    for (std::size_t i = 0; i < curve.size(); ++i) {
      DVE_DEMAND(curve[i].tau_s == pooled[i].tau_s);
      pooled[i].adev += curve[i].adev * curve[i].adev / curves.size();
    }
  }
  for (AllanPoint& p : pooled) p.adev = std::sqrt(p.adev);
  return pooled;
}

}  // namespace dve
