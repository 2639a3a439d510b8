// `dve bench sensors`: the camera and depth models on one 640x480 frame, on one core.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <iostream>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/sensors/d435_depth.h"
#include "sim/sensors/low_light_camera.h"
#include "sim/sensors/motion_blur.h"
#include "sim/scenario/scenario_config.h"
#include "tools/dve/commands.h"
#include "tools/dve/sensor_scene.h"

namespace dve::cli {
namespace {

/// CPU time of this thread [ms]: on a shared machine it leaves out the time the thread waits
/// for a core, which wall time does not.
double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double MedianMs(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

void AddBenchSensorsCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = BenchGroup(app).add_subcommand(
      "sensors",
      "Exposure (motion blur, rolling shutter), low-light camera and D435 depth models on one "
      "640x480 dark-room frame, one core");
  auto frames = std::make_shared<int>(50);
  auto target_ms = std::make_shared<double>(4.0);
  command->add_option("--frames", *frames, "Frames to time (the median is reported)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--target-ms", *target_ms,
                      "Exit 1 when the median exposure + camera + depth time exceeds this [ms]");
  auto pitch_rate_deg_s = std::make_shared<double>(0.0);
  command
      ->add_option("--pitch-rate", *pitch_rate_deg_s,
                   "Also pitch the camera at this rate [deg/s] (about its x axis): paths then "
                   "run across rows and down columns, as in a flight that rocks")
      ->check(CLI::Range(-3600.0, 3600.0));
  command->callback([frames, target_ms, pitch_rate_deg_s, &exit_code] {
    cv::setNumThreads(1);
    // The input: one render of the default scenario (the dark room from the start pose).
    Scenario scenario;
    scenario.Validate();
    double light_level = 1.0;
    const RgbdFrame frame = [&scenario, &light_level] {
      SensorScene scene = MakeSensorScene(scenario, scenario.world.lighting);
      light_level = scene.camera->light_level();
      return scene.camera->Render();
    }();
    const cv::Mat& render = frame.color;
    const cv::Mat& truth = frame.depth;
    const CameraIntrinsics& k = frame.intrinsics;
    // The models as a run makes them, every effect at its default.
    const LowLightCamera camera(scenario.sensors.camera, light_level);
    const D435DepthModel depth(scenario.sensors.depth, k, RandomStream(1, "depth_unit"));
    // The exposure as a run integrates it (sensors.camera_timing), for a camera in flight: the
    // default flight's 0.5 m/s, here sideways (the largest image motion: 4.6 px at 2 m over
    // the 30 ms exposure), while turning at 0.2 rad/s. At rest the smear is a copy.
    const CameraTimingConfig& timing = scenario.sensors.camera_timing;
    const ShutterTiming shutter{timing.SmearS(scenario.sensors.camera.exposure_s),
                                timing.row_readout_s};
    const double pitch_rad_s = *pitch_rate_deg_s * 3.14159265358979323846 / 180.0;
    const CameraTwist flying{Eigen::Vector3d(0.5, 0.0, 0.0),
                             Eigen::Vector3d(pitch_rad_s, 0.2, 0.0)};
    RandomStream camera_stream(1, "camera"), depth_stream(1, "depth"), baseline_stream(1, "base");
    std::vector<double> exposure_ms, camera_ms, depth_ms, total_ms, baseline_ms, wall_ms;
    cv::Mat noise(truth.size(), CV_32FC1);
    // Output buffers kept across frames, as a loop keeps them.
    cv::Mat shown;
    cv::Mat exposed, measured;
    using Clock = std::chrono::steady_clock;
    for (int i = 0; i < *frames; ++i) {
      // Baseline: OpenCV filling one depth frame with Gaussian noise (cv::randn).
      cv::theRNG().state = baseline_stream.NextU64();
      double t0 = ThreadCpuMs();
      cv::randn(noise, 0.0, 1.0);
      baseline_ms.push_back(ThreadCpuMs() - t0);
      const auto wall0 = Clock::now();
      t0 = ThreadCpuMs();
      IntegrateExposure(render, truth, k, flying, shutter, exposed);
      const double t1 = ThreadCpuMs();
      camera.ApplyShown(exposed, camera_stream, shown);
      const double t2 = ThreadCpuMs();
      depth.Apply(truth, k, depth_stream, measured, nullptr);
      const double t3 = ThreadCpuMs();
      wall_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - wall0).count());
      exposure_ms.push_back(t1 - t0);
      camera_ms.push_back(t2 - t1);
      depth_ms.push_back(t3 - t2);
      total_ms.push_back(t3 - t0);
    }
    const double total = MedianMs(total_ms), baseline = MedianMs(baseline_ms);
    std::printf("sensors: %d frames of %dx%d (a render of the dark room), one thread, median CPU time\n",
                *frames, render.cols, render.rows);
    std::printf("  exposure       %7.3f ms  (blur and rolling shutter, 0.5 m/s and 0.2 rad/s, pitch "
                "%.3g deg/s)\n",
                MedianMs(exposure_ms), *pitch_rate_deg_s);
    std::printf("  camera model   %7.3f ms\n", MedianMs(camera_ms));
    std::printf("  depth model    %7.3f ms\n", MedianMs(depth_ms));
    std::printf("  exposure + camera + depth %.3f ms  (target <= %.3g ms: %s)\n", total, *target_ms,
                total <= *target_ms ? "met" : "MISSED");
    std::printf("  wall time of exposure + camera + depth %.3f ms (includes waiting for a core)\n",
                MedianMs(wall_ms));
    std::printf("  baseline cv::randn on one 640x480 float frame %.3f ms; the three = %.1fx\n",
                baseline, total / baseline);
    exit_code = total <= *target_ms ? kExitSuccess : kExitCriteriaFailed;
  });
}

}  // namespace dve::cli
