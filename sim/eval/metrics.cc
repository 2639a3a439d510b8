#include "sim/eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "estimator/core/so3.h"

namespace dve::eval {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Angle of a rotation matrix [rad], robust to round-off just outside [-1, 1].
double RotationAngle(const Eigen::Matrix3d& R) {
  return std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0));
}

Eigen::Isometry3d ToIsometry(const StampedPose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = pose.q_WB.toRotationMatrix();
  X.translation() = pose.p_WB;
  return X;
}

std::vector<double> CumulativeDistances(const Trajectory& trajectory) {
  std::vector<double> distances(trajectory.size(), 0.0);
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    distances[i] = distances[i - 1] + (trajectory[i].p_WB - trajectory[i - 1].p_WB).norm();
  }
  return distances;
}

}  // namespace

ErrorStatistics Summarize(std::vector<double> values) {
  ErrorStatistics s;
  s.count = values.size();
  if (values.empty()) return s;
  const double n = double(values.size());
  double sum = 0.0, sum_sq = 0.0;
  for (const double v : values) {
    sum += v;
    sum_sq += v * v;
  }
  s.mean = sum / n;
  s.rmse = std::sqrt(sum_sq / n);
  double centred = 0.0;
  for (const double v : values) centred += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(centred / n);
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.max = values.back();
  const std::size_t mid = values.size() / 2;
  s.median = values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
  return s;
}

MatchedTrajectories Match(const Trajectory& gt, const Trajectory& est,
                          const std::vector<AssociatedPair>& pairs) {
  MatchedTrajectories matched;
  matched.gt.reserve(pairs.size());
  matched.est.reserve(pairs.size());
  for (const AssociatedPair& pair : pairs) {
    matched.gt.push_back(gt.at(pair.gt_index));
    matched.est.push_back(est.at(pair.est_index));
  }
  return matched;
}

AbsoluteError ComputeAbsoluteError(const MatchedTrajectories& matched, Alignment alignment) {
  std::vector<Eigen::Vector3d> p_est, p_gt;
  for (std::size_t i = 0; i < matched.gt.size(); ++i) {
    p_est.push_back(matched.est[i].p_WB);
    p_gt.push_back(matched.gt[i].p_WB);
  }
  AbsoluteError result;
  result.transform = Align(p_est, p_gt, alignment);
  std::vector<double> translation, rotation;
  for (std::size_t i = 0; i < matched.gt.size(); ++i) {
    const Eigen::Vector3d error_W = result.transform.Apply(p_est[i]) - p_gt[i];
    translation.push_back(error_W.norm());
    const Eigen::Matrix3d R_est_aligned =
        result.transform.R * matched.est[i].q_WB.toRotationMatrix();
    rotation.push_back(
        RotationAngle(matched.gt[i].q_WB.toRotationMatrix().transpose() * R_est_aligned) *
        kRadToDeg);
    result.per_axis.push_back({matched.gt[i].t, error_W});
  }
  result.translation_m = Summarize(std::move(translation));
  result.rotation_deg = Summarize(std::move(rotation));
  return result;
}

std::vector<double> DefaultRelativeLengths(double gt_path_length_m) {
  std::vector<double> lengths;
  for (const double fraction : {0.1, 0.2, 0.3, 0.4, 0.5}) {
    lengths.push_back(std::floor(fraction * gt_path_length_m * 100.0) / 100.0);
  }
  return lengths;
}

std::vector<RelativeError> ComputeRelativeErrors(const MatchedTrajectories& matched,
                                                 const std::vector<double>& lengths_m,
                                                 double scale) {
  const std::vector<double> distances = CumulativeDistances(matched.gt);
  const std::size_t n = matched.gt.size();
  std::vector<RelativeError> results;
  for (const double length : lengths_m) {
    std::vector<double> translation, percent, rotation, yaw, gravity;
    const double max_distance_error = 0.2 * length;
    for (std::size_t i = 0; i < n; ++i) {
      // The end pose whose travelled distance best matches d_i + L; distances only grow, so the
      // search can stop once they pass the target by more than the tolerance.
      std::size_t best = n;
      double best_error = max_distance_error;
      for (std::size_t j = i; j < n; ++j) {
        const double error = std::fabs(distances[j] - (distances[i] + length));
        if (error < best_error) {
          best_error = error;
          best = j;
        }
        if (distances[j] > distances[i] + length + max_distance_error) break;
      }
      if (best == n) continue;
      const Eigen::Isometry3d gt_relative =
          ToIsometry(matched.gt[i]).inverse() * ToIsometry(matched.gt[best]);
      Eigen::Isometry3d est_relative =
          ToIsometry(matched.est[i]).inverse() * ToIsometry(matched.est[best]);
      est_relative.translation() *= scale;
      const Eigen::Isometry3d E = gt_relative.inverse() * est_relative;
      // Express the rotation error in the world frame, at the end pose of the estimate.
      const Eigen::Matrix3d R_end = matched.est[best].q_WB.toRotationMatrix();
      const Eigen::Matrix3d E_world = R_end * E.linear() * R_end.transpose();
      const Eigen::Vector3d rpy = so3::ToRollPitchYaw(Eigen::Quaterniond(E_world));
      translation.push_back(E.translation().norm());
      percent.push_back(E.translation().norm() / length * 100.0);
      rotation.push_back(RotationAngle(E.linear()) * kRadToDeg);
      yaw.push_back(std::fabs(rpy.z()) * kRadToDeg);
      gravity.push_back(std::hypot(rpy.x(), rpy.y()) * kRadToDeg);
    }
    RelativeError r;
    r.length_m = length;
    r.translation_m = Summarize(std::move(translation));
    r.translation_percent = Summarize(std::move(percent));
    r.rotation_deg = Summarize(std::move(rotation));
    r.yaw_deg = Summarize(std::move(yaw));
    r.gravity_deg = Summarize(std::move(gravity));
    results.push_back(r);
  }
  return results;
}

FinalDrift ComputeFinalDrift(const MatchedTrajectories& matched,
                             const SimilarityTransform& transform) {
  FinalDrift drift;
  if (matched.gt.empty()) return drift;
  drift.distance_travelled_m = PathLength(matched.gt);
  drift.final_error_m =
      (transform.Apply(matched.est.back().p_WB) - matched.gt.back().p_WB).norm();
  if (drift.distance_travelled_m > 0.0) {
    drift.final_error_percent = drift.final_error_m / drift.distance_travelled_m * 100.0;
  }
  return drift;
}

}  // namespace dve::eval
