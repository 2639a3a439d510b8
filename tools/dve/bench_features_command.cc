// `dve bench features`: the front end (visual + depth score maps, selection of ~100 keypoints,
// modified BRAND) on one 640 x 480 RGB-D frame, against OpenCV's ORB detectAndCompute with 500
// features on the same image, single-threaded.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

#include "estimator/features/feature_extractor.h"
#include "tools/dve/commands.h"
#include "tools/dve/synthetic_rgbd.h"

namespace dve::cli {
namespace {

struct BenchOptions {
  int repetitions = 200;
  double max_median_ms = 6.0;
};

// CPU time of this thread [ms]: what one core spends, without the time the thread waits while
// other processes hold the CPU (shared CI machines).
double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Timing {
  double cpu_ms = 0.0;   ///< median thread CPU time [ms]
  double wall_ms = 0.0;  ///< median wall time [ms]
};

double Median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

Timing Measure(int repetitions, const std::function<void()>& work) {
  work();  // warm-up: first-touch allocations and caches
  std::vector<double> cpu, wall;
  for (int i = 0; i < repetitions; ++i) {
    const double cpu_start = ThreadCpuMs();
    const auto wall_start = std::chrono::steady_clock::now();
    work();
    wall.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start)
            .count());
    cpu.push_back(ThreadCpuMs() - cpu_start);
  }
  return {Median(cpu), Median(wall)};
}

int RunBench(const BenchOptions& options) {
  cv::setNumThreads(1);
  testing::SyntheticWorld world;
  world.light = 1.0;
  const RgbdFrame frame = testing::RenderSynthetic(
      world, testing::LookPose({0.35, 0.1, 1.0}, Eigen::Vector3d(-0.12, 1.0, -0.3)));

  FeatureExtractor extractor(FeaturesConfig{});
  FrontEndReport report;
  const Timing front_end =
      Measure(options.repetitions, [&] { extractor.Extract(frame, &report); });

  const cv::Mat gray = ToGray(frame.color);
  cv::Ptr<cv::ORB> orb = cv::ORB::create(500);
  std::vector<cv::KeyPoint> orb_keypoints;
  cv::Mat orb_descriptors;
  const Timing orb_timing = Measure(options.repetitions, [&] {
    orb->detectAndCompute(gray, cv::noArray(), orb_keypoints, orb_descriptors);
  });

  const int features = report.visual_count + report.depth_count + report.multimodal_count;
  std::printf("frame: 640 x 480 synthetic RGB-D (textured box on a floor), 1 OpenCV thread, "
              "medians of %d runs\n", options.repetitions);
  std::printf("%-38s %10s %10s\n", "", "CPU [ms]", "wall [ms]");
  std::printf("%-38s %10.3f %10.3f   %d features (%d visual, %d depth, %d multimodal)\n",
              "front end (detect + modified BRAND)", front_end.cpu_ms, front_end.wall_ms, features,
              report.visual_count, report.depth_count, report.multimodal_count);
  std::printf("%-38s %10.3f %10.3f   %zu features\n", "OpenCV ORB detectAndCompute (500)",
              orb_timing.cpu_ms, orb_timing.wall_ms, orb_keypoints.size());
  std::printf("%-38s %10.3f %10.3f\n", "ratio front end / ORB", front_end.cpu_ms / orb_timing.cpu_ms,
              front_end.wall_ms / orb_timing.wall_ms);
  const bool met = front_end.cpu_ms <= options.max_median_ms;
  std::printf("target: front-end median CPU time <= %.3g ms: %s\n", options.max_median_ms,
              met ? "met" : "NOT met");
  return met ? kExitSuccess : kExitCriteriaFailed;
}

}  // namespace

void AddBenchFeaturesCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = BenchGroup(app).add_subcommand(
      "features", "Front-end detection + description (~100 keypoints) vs OpenCV ORB (500)");
  auto options = std::make_shared<BenchOptions>();
  command->add_option("--repetitions", options->repetitions, "Timed runs of each")
      ->check(CLI::Range(1, 100000));
  command->add_option("--max-median-ms", options->max_median_ms,
                      "Exit 1 if the front end's median CPU time exceeds this [ms]")
      ->check(CLI::PositiveNumber);
  command->callback([options, &exit_code] { exit_code = RunBench(*options); });
}

}  // namespace dve::cli
