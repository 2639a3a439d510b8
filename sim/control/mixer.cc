#include "sim/control/mixer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <limits>

#include "estimator/core/assert.h"

namespace dve {
namespace {

// Largest s in [0, 1] with lower <= base + s * step <= upper, or -1 when base itself is out.
double LargestFeasibleScale(const Eigen::VectorXd& base, const Eigen::VectorXd& step,
                            const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  constexpr double kSlack = 1e-12;  // round-off of the pseudo-inverse
  if ((base.array() < lower.array() - kSlack).any() ||
      (base.array() > upper.array() + kSlack).any()) {
    return -1.0;
  }
  double s = 1.0;
  for (Eigen::Index i = 0; i < base.size(); ++i) {
    if (step[i] > 0.0) s = std::min(s, (upper[i] - base[i]) / step[i]);
    if (step[i] < 0.0) s = std::min(s, (lower[i] - base[i]) / step[i]);
  }
  return std::max(0.0, s);
}

}  // namespace

Mixer::Mixer(const MultirotorGeometry& geometry) {
  const int n = static_cast<int>(geometry.rotors.size());
  DVE_DEMAND(n >= 4);
  allocation_.resize(4, n);
  lower_.resize(n);
  upper_.resize(n);
  for (int i = 0; i < n; ++i) {
    const RotorGeometry& r = geometry.rotors[i];
    allocation_(0, i) = r.axis_B.z();
    allocation_.block<3, 1>(1, i) = r.p_B.cross(r.axis_B) + r.reaction_torque_per_newton * r.axis_B;
    lower_[i] = r.thrust_min_N;
    upper_[i] = r.thrust_max_N;
  }
  inverse_ = allocation_.completeOrthogonalDecomposition().pseudoInverse();
  // Collective thrust must raise every rotor (true for any upward-facing layout), so that
  // shifting the collective moves all rotors the same way.
  DVE_DEMAND((inverse_.col(0).array() > 0.0).all());
}

Eigen::Vector4d Mixer::Wrench(const Eigen::VectorXd& thrusts_N) const {
  return allocation_ * thrusts_N;
}

MixerResult Mixer::Mix(double thrust_N, const Eigen::Vector3d& torque_B) const {
  MixerResult result;
  const Eigen::VectorXd collective = inverse_.col(0) * thrust_N;
  const Eigen::VectorXd tilt = inverse_.col(1) * torque_B.x() + inverse_.col(2) * torque_B.y();
  const Eigen::VectorXd yaw = inverse_.col(3) * torque_B.z();
  const Eigen::VectorXd unit_collective = inverse_.col(0);

  Eigen::VectorXd f = collective + tilt + yaw;
  if (LargestFeasibleScale(f, Eigen::VectorXd::Zero(f.size()), lower_, upper_) >= 0.0) {
    result.thrusts_N = f;
    return result;
  }
  // 1. Keep collective and tilt, take as much yaw as fits.
  const double yaw_scale = LargestFeasibleScale(collective + tilt, yaw, lower_, upper_);
  if (yaw_scale >= 0.0) {
    result.yaw_reduced = true;
    result.thrusts_N = collective + tilt + yaw_scale * yaw;
    return result;
  }
  result.yaw_reduced = true;
  // 2. Tilt alone does not fit around this collective: shift all rotors together so that the
  // tilt fits if its spread allows, else cut the tilt to the spread the limits leave.
  Eigen::VectorXd spread = tilt;
  const double range = (upper_ - lower_).minCoeff();
  const double tilt_span = tilt.maxCoeff() - tilt.minCoeff();
  if (tilt_span > range) {
    result.tilt_reduced = true;
    spread *= range / tilt_span;
  }
  // Choose the shift closest to the requested collective that puts every rotor in range.
  double shift_low = -std::numeric_limits<double>::infinity();
  double shift_high = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const double base = collective[i] + spread[i];
    shift_low = std::max(shift_low, (lower_[i] - base) / unit_collective[i]);
    shift_high = std::min(shift_high, (upper_[i] - base) / unit_collective[i]);
  }
  const double shift = std::clamp(0.0, shift_low, std::max(shift_low, shift_high));
  f = collective + spread + shift * unit_collective;
  const Eigen::VectorXd clamped = f.cwiseMax(lower_).cwiseMin(upper_);
  result.clamped = (clamped - f).cwiseAbs().maxCoeff() > 1e-9;
  result.thrusts_N = clamped;
  return result;
}

}  // namespace dve
