// `dve bench filter`: the robot-centric EKF's two hot paths with a full state of 25 features.
//  - one IMU propagation step (mean and covariance), against the dense Phi P Phi^T product it
//    replaces, measured in the same run;
//  - one camera update of 25 tracked features (match, gate, 25 sequential Joseph updates,
//    feature management, health check), without the front end.
// Exit 0 when both medians meet their targets (50 us, 2 ms), 1 when one does not.
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "estimator/core/so3.h"
#include "estimator/filter/robocentric_ekf.h"
#include "sim/random/random_stream.h"
#include "tools/dve/commands.h"

namespace dve::cli {
namespace {

using Clock = std::chrono::steady_clock;

double MedianUs(std::vector<double> samples) {
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
  return samples[samples.size() / 2];
}

template <class F>
double TimeUs(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

/// Detections of `count` landmarks fixed in front of a camera at rest, with random descriptors.
FeatureList MakeScene(int count, const CameraIntrinsics& k, RandomStream& random) {
  FeatureList out;
  for (int i = 0; i < count; ++i) {
    Feature f;
    // A 5x5 grid with jitter keeps the features apart, as the front end's selection does.
    const int gx = i % 5, gy = i / 5;
    f.uv_px = {(gx + 0.5 + random.Uniform(-0.2, 0.2)) * k.width_px / 5.0,
               (gy + 0.5 + random.Uniform(-0.2, 0.2)) * k.height_px / 5.0};
    f.depth_m = random.Uniform(1.5, 5.0);
    f.score = random.Uniform01();
    f.modality = static_cast<FeatureModality>(i % 3);
    for (int b = 0; b < 256; ++b) f.descriptor[b] = (random.NextU64() & 1u) != 0;
    out.push_back(f);
  }
  return out;
}

int RunFilterBench(int propagation_iterations, int update_iterations) {
  FilterConfig config;
  const int kFeatures = config.features.max_features;
  filter::RobocentricEkf ekf(config);
  filter::NavState nav;
  Eigen::Matrix<double, filter::kNavDim, filter::kNavDim> P0 =
      Eigen::Matrix<double, filter::kNavDim, filter::kNavDim>::Identity() * 1e-4;
  ekf.Initialize(nav, P0);
  const CameraIntrinsics intrinsics;
  RandomStream random(1, "bench/filter");
  const FeatureList scene = MakeScene(kFeatures, intrinsics, random);
  ekf.Update(0, scene, intrinsics);  // fills every slot
  filter::ImuInterval imu;
  imu.f_m = {0.0, 0.0, config.gravity};
  imu.w_m = {0.01, -0.02, 0.03};
  imu.dt = 0.005;
  TimeNs t = 0;
  for (int i = 0; i < 20; ++i) ekf.Propagate(t += PeriodNs(200.0), imu);
  if (ekf.state().ActiveCount() != kFeatures) {
    std::fprintf(stderr, "dve bench filter: expected %d tracked features, got %d\n", kFeatures,
                 ekf.state().ActiveCount());
    return kExitCriteriaFailed;
  }

  // Propagation: one step of the full filter, and the dense product as the baseline.
  std::vector<double> propagate_us, dense_us;
  filter::RobocentricEkf propagating = ekf;
  for (int i = 0; i < propagation_iterations; ++i) {
    propagate_us.push_back(TimeUs([&] { propagating.Propagate(t + i + 1, imu); }));
  }
  const int n = filter::FeatureIndex(kFeatures);
  const Eigen::MatrixXd Phi =
      Eigen::MatrixXd::Identity(n, n) + 1e-3 * Eigen::MatrixXd::Ones(n, n);
  Eigen::MatrixXd P = ekf.state().covariance, out(n, n);
  for (int i = 0; i < propagation_iterations; ++i) {
    dense_us.push_back(TimeUs([&] { out.noalias() = Phi * P * Phi.transpose(); }));
    P(0, 0) = out(0, 0) * 1e-9 + 1.0;  // keep the product live
  }

  // Update: 25 matched features on a copy of the same state each time (the copy is not timed).
  std::vector<double> update_us;
  int used = 0;
  for (int i = 0; i < update_iterations; ++i) {
    filter::RobocentricEkf copy = ekf;
    FeatureList detections = scene;
    for (Feature& f : detections) f.uv_px += Eigen::Vector2d(random.Normal(), random.Normal());
    filter::FrameReport report;
    update_us.push_back(TimeUs([&] { report = copy.Update(t, detections, intrinsics); }));
    used = report.used.Total();
  }

  const double propagate = MedianUs(propagate_us), dense = MedianUs(dense_us);
  const double update = MedianUs(update_us);
  std::printf("dve bench filter (%d features, state dimension %d)\n", kFeatures, n);
  std::printf("  propagation step   median %8.2f us  (target <= 50 us, %d runs)\n", propagate,
              propagation_iterations);
  std::printf("  baseline dense Phi P Phi^T median %8.2f us  (propagation = %.2fx of it)\n",
              dense, propagate / dense);
  std::printf("  update, %d used    median %8.2f us  (target <= 2000 us, %d runs)\n", used,
              update, update_iterations);
  const bool ok = propagate <= 50.0 && update <= 2000.0 && used == kFeatures;
  std::printf("  %s\n", ok ? "targets met" : "TARGETS MISSED");
  return ok ? kExitSuccess : kExitCriteriaFailed;
}

}  // namespace

void AddBenchFilterCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = BenchGroup(app).add_subcommand(
      "filter", "EKF propagation step and 25-feature update (medians, against targets)");
  auto propagation_iterations = std::make_shared<int>(2000);
  auto update_iterations = std::make_shared<int>(200);
  command->add_option("--propagation-runs", *propagation_iterations, "Timed propagation steps")
      ->check(CLI::Range(1, 1000000));
  command->add_option("--update-runs", *update_iterations, "Timed updates")
      ->check(CLI::Range(1, 100000));
  command->callback([=, &exit_code] {
    exit_code = RunFilterBench(*propagation_iterations, *update_iterations);
  });
}

}  // namespace dve::cli
