#pragma once

#include <vector>

#include "estimator/estimator.h"
#include "tests/test_utilities/synthetic_vio.h"

/// Runs the estimator facade on a synthetic scenario (synthetic_vio.h): every IMU sample, and
/// the detections of every camera frame, in time order. Link dve_estimator and dve_random.
namespace dve::testing {

struct RunSample {
  StateEstimate estimate;  ///< after the camera update
  TruthPoint truth;        ///< at the same time
  EstimatorUpdateReport report;
};

struct RunLog {
  std::vector<RunSample> frames;
  Eigen::Vector3d true_gyro_bias = Eigen::Vector3d::Zero();  ///< at the end
  double distance_m = 0.0;  ///< length of the true path [m]
};

/// Runs from t = 0 for `duration_s`. The estimator must be started (InitializeFromState) or
/// start itself from a static period.
template <class Trajectory>
RunLog RunSynthetic(SyntheticVio<Trajectory>& sim, Estimator& estimator, double duration_s) {
  RunLog log;
  const TimeNs end = SecondsToNs(duration_s);
  const TimeNs camera_period = sim.camera_period_ns();
  Eigen::Vector3d last_p = sim.trajectory().At(0.0).p_WI;
  for (;;) {
    const ImuSample imu = sim.NextImu();
    if (imu.t > end) break;
    estimator.AddImu(imu);
    if (imu.t > 0 && imu.t % camera_period == 0) {
      RunSample s;
      s.report = estimator.AddFeatures(imu.t, sim.Features(imu.t), sim.config().intrinsics);
      s.estimate = estimator.Estimate();
      s.truth = sim.trajectory().At(ToSeconds(imu.t));
      log.distance_m += (s.truth.p_WI - last_p).norm();
      last_p = s.truth.p_WI;
      log.frames.push_back(s);
    }
  }
  log.true_gyro_bias = sim.gyro_bias();
  return log;
}

}  // namespace dve::testing
