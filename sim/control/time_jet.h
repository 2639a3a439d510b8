#pragma once

#include <cmath>

namespace dve {

/// A scalar function of time with its first two time derivatives, so the hand-held path and the
/// references get velocities and accelerations analytically (forward-mode differentiation).
struct TimeJet {
  double v = 0.0;   ///< value
  double d = 0.0;   ///< first time derivative [1/s]
  double dd = 0.0;  ///< second time derivative [1/s^2]

  static TimeJet Constant(double value) { return {value, 0.0, 0.0}; }
};

inline TimeJet operator+(const TimeJet& a, const TimeJet& b) {
  return {a.v + b.v, a.d + b.d, a.dd + b.dd};
}
inline TimeJet operator-(const TimeJet& a, const TimeJet& b) {
  return {a.v - b.v, a.d - b.d, a.dd - b.dd};
}
inline TimeJet operator-(const TimeJet& a) { return {-a.v, -a.d, -a.dd}; }
inline TimeJet operator*(double s, const TimeJet& a) { return {s * a.v, s * a.d, s * a.dd}; }
inline TimeJet operator*(const TimeJet& a, const TimeJet& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
inline TimeJet Sin(const TimeJet& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {s, c * a.d, c * a.dd - s * a.d * a.d};
}
inline TimeJet Cos(const TimeJet& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {c, -s * a.d, -s * a.dd - c * a.d * a.d};
}

/// Minimum-jerk blend 10 s^3 - 15 s^4 + 6 s^5 of a jet s in [0, 1] (clamped outside): zero
/// first and second derivatives at both ends.
inline TimeJet MinimumJerk(const TimeJet& s) {
  if (s.v <= 0.0) return TimeJet::Constant(0.0);
  if (s.v >= 1.0) return TimeJet::Constant(1.0);
  const double x = s.v;
  const double f = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
  const double df = 30.0 * x * x * (1.0 - x) * (1.0 - x);
  const double ddf = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x);
  return {f, df * s.d, ddf * s.d * s.d + df * s.dd};
}

/// Integral over [0, s] of MinimumJerk: 2.5 s^4 - 3 s^5 + s^6 (1/2 at s = 1), clamped.
inline TimeJet IntegratedMinimumJerk(const TimeJet& s) {
  if (s.v <= 0.0) return TimeJet::Constant(0.0);
  if (s.v >= 1.0) return {0.5 + (s.v - 1.0), s.d, s.dd};
  const double x = s.v;
  const double f = x * x * x * x * (2.5 + x * (-3.0 + x));
  const double df = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
  const double ddf = 30.0 * x * x * (1.0 - x) * (1.0 - x);
  return {f, df * s.d, ddf * s.d * s.d + df * s.dd};
}

}  // namespace dve
