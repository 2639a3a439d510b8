// The estimator on synthetic scenarios without rendering (tests/test_utilities/synthetic_vio.h):
// a known landmark map projected with 1 px noise, IMU from an analytic loop with the Kalibr
// noise model of a VN-100, the filter told the true noise levels.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "estimator/estimator.h"
#include "tests/test_utilities/synthetic_vio.h"
#include "tests/test_utilities/synthetic_vio_run.h"
#include "tests/estimator/loop_scenario.h"

namespace dve {
namespace {

using namespace loop_scenario;

TEST(SyntheticVioTest, TrajectoryRatesMatchItsPoses) {
  // The analytic rate and acceleration against central differences of the analytic pose and
  // velocity (h = 1e-5 s: truncation ~h^2 * |third derivative| ~ 1e-10 here).
  const LoopTrajectory traj;
  const double h = 1e-5;
  for (const double t : {0.3, 7.7, 31.0}) {
    const auto a = traj.At(t - h), b = traj.At(t + h), c = traj.At(t);
    const Eigen::Vector3d w_numeric =
        so3::Log(Eigen::Quaterniond(a.R_WI.transpose() * b.R_WI)) / (2 * h);
    EXPECT_LT((w_numeric - c.w_I).norm(), 1e-8);
    EXPECT_LT(((b.p_WI - a.p_WI) / (2 * h) - c.v_W).norm(), 1e-8);
    EXPECT_LT(((b.v_W - a.v_W) / (2 * h) - c.a_W).norm(), 1e-8);
  }
}

TEST(EstimatorScenarioTest, EstimatesAGyroBiasOf0p01In20Seconds) {
  const Eigen::Vector3d bias(0.01, -0.01, 0.01);
  const RunLog log = RunSeed(11, 20.0, &bias);
  const StateEstimate& last = log.frames.back().estimate;
  ASSERT_EQ(last.status, EstimatorStatus::kTracking);
  std::printf("gyro bias error after 20 s [rad/s]: %.2e %.2e %.2e\n",
              last.gyro_bias_I.x() - log.true_gyro_bias.x(),
              last.gyro_bias_I.y() - log.true_gyro_bias.y(),
              last.gyro_bias_I.z() - log.true_gyro_bias.z());
  // The requirement, per axis. The filter's own sigma after 20 s is ~4e-5 rad/s on x, y
  // and ~2.7e-4 rad/s on z (about the vertical, seen only through the camera): 1e-3 is 3.8
  // sigma there (10 other seeds: largest |error| 4.7e-4).
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(last.gyro_bias_I[k], log.true_gyro_bias[k], 1e-3);
}

TEST(EstimatorScenarioTest, LoopOf60SecondsDriftsLessThanOnePercent) {
  const RunLog log = RunSeed(21, 60.0);
  const auto& last = log.frames.back();
  ASSERT_EQ(last.estimate.status, EstimatorStatus::kTracking);
  const double drift = (last.truth.p_WI - last.estimate.p_WB).norm();
  std::printf("60 s loop: distance %.2f m, final position error %.4f m (%.3f %%)\n",
              log.distance_m, drift, 100.0 * drift / log.distance_m);
  EXPECT_GT(log.distance_m, 15.0);  // the loop really was travelled
  EXPECT_LT(drift, 0.01 * log.distance_m);  // the requirement
}

TEST(EstimatorScenarioTest, ReportsCountsByModality) {
  const RunLog log = RunSeed(5, 3.0);
  int used = 0;
  for (const auto& f : log.frames) {
    const filter::FrameReport& r = f.report.frame;
    // Every stage is a subset of the one before, per modality.
    for (int m = 0; m < 3; ++m) {
      EXPECT_LE(r.matched.counts[m], r.detected.counts[m]);
      EXPECT_LE(r.gated.counts[m] + r.used.counts[m], r.matched.counts[m]);
      EXPECT_EQ(r.gated.counts[m] + r.used.counts[m], r.matched.counts[m]);
    }
    EXPECT_LE(r.tracked_after, 25);
    used += r.used.Total();
  }
  const filter::FrameReport& first = log.frames.front().report.frame;
  EXPECT_EQ(first.tracked_before, 0);
  EXPECT_EQ(first.initialised.Total(), 25);  // the first frame fills every slot
  EXPECT_EQ(first.depth_initialised, 25);    // all landmarks are within the depth range
  // The map's modalities are uniform; each modality gets used.
  const filter::FrameReport& later = log.frames.back().report.frame;
  for (int m = 0; m < 3; ++m) EXPECT_GT(later.used.counts[m], 0);
  EXPECT_GT(used, 25 * 25);
}

TEST(EstimatorScenarioTest, SameSeedGivesByteIdenticalTrajectories) {
  const auto bytes = [](const RunLog& log) {
    std::string out;
    for (const auto& f : log.frames) {
      const StateEstimate& e = f.estimate;
      out.append(reinterpret_cast<const char*>(e.p_WB.data()), 3 * sizeof(double));
      out.append(reinterpret_cast<const char*>(e.q_WB.coeffs().data()), 4 * sizeof(double));
      out.append(reinterpret_cast<const char*>(e.v_WB_W.data()), 3 * sizeof(double));
      out.append(reinterpret_cast<const char*>(e.covariance.data()),
                 kNavErrorDim * kNavErrorDim * sizeof(double));
    }
    return out;
  };
  const std::string a = bytes(RunSeed(3, 5.0));
  const std::string b = bytes(RunSeed(3, 5.0));
  const std::string c = bytes(RunSeed(4, 5.0));
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);  // the seed matters, so the comparison can fail
}

TEST(EstimatorScenarioTest, WorksWithoutDepth) {
  // Depth missing everywhere: every feature starts from the inverse-depth prior.
  SyntheticVioConfig sc;
  sc.max_depth_m = 0.1;
  SyntheticVio<LoopTrajectory> sim(sc, LoopTrajectory{}, Room(), 9);
  Estimator estimator(ConfigFor(sc));
  StateEstimate start = testing::TruthEstimate(LoopTrajectory{}, 0, Eigen::Vector3d::Zero(),
                                               Eigen::Vector3d::Zero());
  start.covariance = StartSigmas().cwiseAbs2().asDiagonal();
  estimator.InitializeFromState(start);
  const RunLog log = testing::RunSynthetic(sim, estimator, 10.0);
  int depth_initialised = 0;
  for (const auto& f : log.frames) depth_initialised += f.report.frame.depth_initialised;
  EXPECT_EQ(depth_initialised, 0);
  const auto& last = log.frames.back();
  EXPECT_EQ(last.estimate.status, EstimatorStatus::kTracking);
  const double error = (last.truth.p_WI - last.estimate.p_WB).norm();
  std::printf("no depth, 10 s: distance %.2f m, final error %.3f m\n", log.distance_m, error);
  // Scale comes from the IMU and parallax alone, and every new feature starts from a prior, so
  // this is far from the 1 % of the depth-aided case (measured: 24 % after 10 s). The bound says
  // only that it keeps tracking without running away.
  EXPECT_LT(error, 0.4 * log.distance_m);
}


/// Starts the loop scenario at the truth, for the divergence tests.
struct LoopRun {
  SyntheticVioConfig sc;
  SyntheticVio<LoopTrajectory> sim{sc, LoopTrajectory{}, Room(), 17};
  std::unique_ptr<Estimator> estimator;
  explicit LoopRun(const FilterConfig& config) {
    estimator = std::make_unique<Estimator>(config);
    StateEstimate start = testing::TruthEstimate(LoopTrajectory{}, 0, Eigen::Vector3d::Zero(),
                                                 Eigen::Vector3d::Zero());
    start.covariance = StartSigmas().cwiseAbs2().asDiagonal();
    estimator->InitializeFromState(start);
  }
};

TEST(EstimatorDivergenceTest, ReportsAStreakOfGatedFramesWithItsTime) {
  // From t = 2 s every detection is moved by 10 px in a direction that turns by 60 degrees per
  // frame, so consecutive frames disagree by 10 px and no offset repeats within the 4 frames a
  // feature survives (max_misses 3). A search window of 30 px still finds them; the 9.21 gate
  // rejects them (chi2 ~ 100 px^2 / 1.2 px^2), also for features initialised on a moved frame.
  FilterConfig config = ConfigFor(SyntheticVioConfig{});
  config.features.search_min_radius_px = 30.0;
  LoopRun run(config);
  const TimeNs camera = run.sim.camera_period_ns();
  const TimeNs corrupt_from = SecondsToNs(2.0);
  TimeNs first_diverged_report = -1;
  int frame = 0;
  for (;;) {
    const ImuSample imu = run.sim.NextImu();
    if (imu.t > SecondsToNs(5.0)) break;
    run.estimator->AddImu(imu);
    if (imu.t == 0 || imu.t % camera != 0) continue;
    FeatureList features = run.sim.Features(imu.t);
    if (imu.t >= corrupt_from) {
      const double angle = frame * M_PI / 3.0;
      for (Feature& f : features) f.uv_px += 10.0 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      ++frame;
    }
    const EstimatorUpdateReport r =
        run.estimator->AddFeatures(imu.t, features, run.sim.config().intrinsics);
    if (imu.t < corrupt_from) {
      ASSERT_EQ(r.status, EstimatorStatus::kTracking);
    }
    if (r.status == EstimatorStatus::kDiverged && first_diverged_report < 0) {
      first_diverged_report = imu.t;
    }
  }
  const filter::Divergence& d = run.estimator->divergence();
  ASSERT_TRUE(d.diverged);
  EXPECT_THAT(d.reason, ::testing::HasSubstr("gated for 10 frames"));
  // The tenth corrupted frame, reported by that frame's update.
  EXPECT_EQ(d.t, corrupt_from + 9 * camera);
  EXPECT_EQ(first_diverged_report, d.t);
  EXPECT_EQ(run.estimator->Estimate().status, EstimatorStatus::kDiverged);
}

TEST(EstimatorDivergenceTest, ReportsAnImplausibleSpeedAndFreezes) {
  LoopRun run(ConfigFor(SyntheticVioConfig{}));
  for (int k = 0; k < 400; ++k) {
    ImuSample imu = run.sim.NextImu();
    if (k >= 200) imu.f_I.x() += 1000.0;  // a broken accelerometer from t = 1 s
    run.estimator->AddImu(imu);
  }
  const filter::Divergence& d = run.estimator->divergence();
  ASSERT_TRUE(d.diverged);
  EXPECT_EQ(d.reason, "implausible speed");
  // 1000 m/s^2 passes 50 m/s within 0.05 s of t = 1 s (10 samples at 200 Hz).
  EXPECT_GT(d.t, SecondsToNs(1.0));
  EXPECT_LE(d.t, SecondsToNs(1.06));
  const StateEstimate frozen = run.estimator->Estimate();
  EXPECT_TRUE(frozen.p_WB.allFinite());
  run.estimator->AddImu(run.sim.NextImu());
  EXPECT_EQ(run.estimator->Estimate().p_WB, frozen.p_WB);  // no further garbage
}

}  // namespace
}  // namespace dve
