#pragma once

#include <functional>
#include <vector>

/// Allan deviation of a uniformly sampled rate signal, for checking IMU noise against its
/// datasheet densities (IEEE Std 952 terminology: angle/velocity random walk N at tau = 1 s on
/// the slope -1/2 line, rate random walk K at tau = 3 s on the slope +1/2 line).
namespace dve {

struct AllanPoint {
  double tau_s = 0.0;  ///< cluster time [s]
  double adev = 0.0;   ///< Allan deviation [signal unit]
};

/// Overlapping Allan deviation at cluster size m samples (sample interval dt_s): from the
/// integrated signal theta, AVAR = sum (theta[k+2m] - 2 theta[k+m] + theta[k])^2 /
/// (2 tau^2 (n - 2m)). Requires 1 <= m and 2m < n.
double OverlappingAllanDeviation(const std::vector<double>& samples, double dt_s, long m);

/// The curve at cluster sizes spaced `per_decade` to a decade, from one sample up to n / 9.
std::vector<AllanPoint> AllanDeviationCurve(const std::vector<double>& samples, double dt_s,
                                            int per_decade = 10);

/// Least-squares fit of log(adev) = slope * log(tau) + c over tau in [tau_lo, tau_hi];
/// returns the slope. Requires at least two points in the range.
double FitAllanSlope(const std::vector<AllanPoint>& curve, double tau_lo, double tau_hi);

/// Fits a line of the given fixed slope over tau in [tau_lo, tau_hi] and returns its value at
/// tau_read: slope -1/2 read at 1 s gives the white-noise density, slope +1/2 read at 3 s the
/// random walk of the bias.
double ReadAllanLine(const std::vector<AllanPoint>& curve, double tau_lo, double tau_hi,
                     double slope, double tau_read);

/// The curve with the white-noise part N^2 / tau taken out of the Allan variance (points where
/// nothing is left are dropped), so that the random-walk line can be read nearer the crossover.
std::vector<AllanPoint> RemoveWhiteNoise(const std::vector<AllanPoint>& curve,
                                         double white_density);

/// The curve with a modelled part of the Allan variance, variance(tau), taken out (points where
/// nothing is left are dropped): with white noise and bias instability removed, the random
/// walk's line shows.
std::vector<AllanPoint> RemoveVariance(const std::vector<AllanPoint>& curve,
                                       const std::function<double(double tau_s)>& variance);

/// Root-mean-square of curves taken at the same cluster times (for example the three axes of
/// one sensor): the Allan variances average.
std::vector<AllanPoint> PoolAllanCurves(const std::vector<std::vector<AllanPoint>>& curves);

}  // namespace dve
