#pragma once

// The loop scenario shared by the estimator's scenario and consistency tests: the cylinder room,
// the analytic loop, VN-100 noise, a start perturbed by a draw from its own covariance.
#include <Eigen/Core>

#include <vector>

#include "estimator/estimator.h"
#include "tests/test_utilities/synthetic_vio.h"
#include "tests/test_utilities/synthetic_vio_run.h"

namespace dve::loop_scenario {

using testing::LoopTrajectory;
using testing::RunLog;
using testing::SyntheticVio;
using testing::SyntheticVioConfig;
using Sigmas = Eigen::Matrix<double, kNavErrorDim, 1>;

inline FilterConfig ConfigFor(const SyntheticVioConfig& sim) {
  FilterConfig c;
  c.gravity = sim.gravity;
  c.imu_noise.gyro_noise_density = sim.gyro_noise_density;
  c.imu_noise.gyro_bias_random_walk = sim.gyro_bias_random_walk;
  c.imu_noise.accel_noise_density = sim.accel_noise_density;
  c.imu_noise.accel_bias_random_walk = sim.accel_bias_random_walk;
  c.extrinsics.p_IC_m = sim.p_IC;
  c.features.pixel_noise_px = sim.pixel_noise_px;
  c.depth.subpixel_px = sim.depth_subpixel_px;
  c.depth.baseline_m = sim.depth_baseline_m;
  return c;
}

/// Start uncertainty (estimate.h order): position and yaw nearly known (they define the frame),
/// roll/pitch 0.01 rad, velocity 2 cm/s, gyro bias 0.01 rad/s, accel bias 0.05 m/s^2.
inline Sigmas StartSigmas() {
  Sigmas s;
  s << 1e-3, 1e-3, 1e-3, 0.01, 0.01, 1e-3, 0.02, 0.02, 0.02, 0.01, 0.01, 0.01, 0.05, 0.05, 0.05;
  return s;
}

inline const std::vector<testing::Landmark>& Room() {
  // 2500 landmarks on a 5 m cylinder wall; the loop (radius 2.5 m) sees them at 2.5-5 m.
  static const auto map = testing::MakeCylinderRoom(7, 2500, 5.0, -1.0, 3.5);
  return map;
}

/// One run: the truth start perturbed by a draw from StartSigmas (true biases drawn too, unless
/// given), then `duration_s` of the loop.
inline RunLog RunSeed(std::uint64_t seed, double duration_s, const Eigen::Vector3d* gyro_bias = nullptr) {
  RandomStream start_random(seed, "test/start");
  const Sigmas sigmas = StartSigmas();
  SyntheticVioConfig sc;
  for (int k = 0; k < 3; ++k) {
    sc.initial_gyro_bias[k] = sigmas[NavErrorIndex::kGyroBias + k] * start_random.Normal();
    sc.initial_accel_bias[k] = sigmas[NavErrorIndex::kAccelBias + k] * start_random.Normal();
  }
  if (gyro_bias != nullptr) sc.initial_gyro_bias = *gyro_bias;
  SyntheticVio<LoopTrajectory> sim(sc, LoopTrajectory{}, Room(), seed);
  Estimator estimator(ConfigFor(sc));
  const StateEstimate truth = testing::TruthEstimate(LoopTrajectory{}, 0, sc.initial_gyro_bias,
                                                     sc.initial_accel_bias);
  StateEstimate start = testing::PerturbedStart(truth, sigmas, start_random);
  if (gyro_bias != nullptr) start.gyro_bias_I.setZero();  // the bias to find starts unknown
  estimator.InitializeFromState(start);
  return testing::RunSynthetic(sim, estimator, duration_s);
}

}  // namespace dve::loop_scenario
