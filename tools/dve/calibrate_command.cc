// `dve calibrate dark-noise`: the paper's dark-noise intensity I_DN, measured the way the paper
// measures it (mean intensity of images taken where the intensity should be zero), on frames
// rendered with every light off and passed through the scenario's camera model.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <iostream>
#include <memory>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/random/random_stream.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/sensors/low_light_camera.h"
#include "sim/output/atomic_file.h"
#include "tools/dve/commands.h"
#include "tools/dve/sensor_scene.h"

namespace dve::cli {
namespace {

/// The stream of the calibration's camera noise: its own, so that calibrating never shifts the
/// noise of a run.
constexpr const char* kStream = "dark_noise_calibration";

std::string Format(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

int RunDarkNoise(const std::string& scenario_path, int frames, const std::string& out_path) {
  cv::setNumThreads(1);
  const Scenario scenario = LoadScenarioFile(scenario_path);
  SensorScene scene = MakeSensorScene(scenario, LightsOff(scenario.world.lighting));
  const LowLightCamera camera(scenario.sensors.camera, scene.camera->light_level());
  RandomStream stream(scenario.seed, kStream);

  // Statistics of the grey image the front end sees: over all pixels of all frames, and of
  // the per-frame means.
  double sum = 0.0, sum_sq = 0.0, frame_sum = 0.0, frame_sum_sq = 0.0;
  double frame_min = 1e9, frame_max = -1e9;
  double pixels = 0.0;
  cv::Mat shown;
  cv::Mat grey;
  for (int i = 0; i < frames; ++i) {
    scene.HoverUntil(i * scenario.rates.camera_period_ns());
    const RgbdFrame frame = scene.camera->Render();
    camera.ApplyShown(frame.color, stream, shown);
    cv::cvtColor(shown, grey, cv::COLOR_BGR2GRAY);
    cv::Scalar mean, stddev;
    cv::meanStdDev(grey, mean, stddev);
    const double n = static_cast<double>(grey.total());
    sum += mean[0] * n;
    sum_sq += (stddev[0] * stddev[0] + mean[0] * mean[0]) * n;
    pixels += n;
    frame_sum += mean[0];
    frame_sum_sq += mean[0] * mean[0];
    frame_min = std::min(frame_min, mean[0]);
    frame_max = std::max(frame_max, mean[0]);
  }
  const double i_dn = sum / pixels;
  const double pixel_std = std::sqrt(std::max(0.0, sum_sq / pixels - i_dn * i_dn));
  const double frame_mean = frame_sum / frames;
  const double frame_std =
      std::sqrt(std::max(0.0, frame_sum_sq / frames - frame_mean * frame_mean));
  const EmvaPrediction raw = PredictEmva(scenario.sensors.camera, 0.0);
  const CameraIntrinsics& k = scene.camera->renderer().intrinsics();

  std::ostringstream out;
  out << "# I_DN from `dve calibrate dark-noise " << scenario_path << "`: the mean 8-bit grey\n"
      << "# level of " << frames << " frames of " << k.width_px << "x" << k.height_px
      << " rendered with every light off, after the camera model (sensors.camera),\n"
      << "# seed " << scenario.seed << ", stream " << kStream << ". Spread: pixel std "
      << Format(pixel_std) << " DN, frame means " << Format(frame_min) << " to "
      << Format(frame_max) << " DN.\n"
      << "# A scenario fragment: merge it into the scenario whose estimator should use it.\n"
      << "estimator:\n  features:\n    brand:\n      dark_noise_intensity: " << Format(i_dn)
      << "\n";
  WriteFileAtomically(out_path, out.str());

  std::printf("dve calibrate dark-noise: %d frames of %dx%d from camera '%s', every light off (%s)\n",
              frames, k.width_px, k.height_px, scenario.render.camera.c_str(),
              scene.camera->renderer().egl().renderer().c_str());
  std::printf("  light level %g%s\n", scene.camera->light_level(),
              scene.camera->light_level() == 0.0 ? " (no photons reach the sensor)" : "");
  std::printf("  I_DN = %s DN (mean grey level of the dark frames, 8 bit)\n", Format(i_dn).c_str());
  std::printf("  spread: pixel std %s DN; frame means %s to %s DN (std %s DN)\n",
              Format(pixel_std).c_str(), Format(frame_min).c_str(), Format(frame_max).c_str(),
              Format(frame_std).c_str());
  std::printf("  raw dark signal (EMVA 1288): mean %s DN, std %s DN, black level %s DN\n",
              Format(raw.mean_dn).c_str(), Format(std::sqrt(raw.variance_dn2)).c_str(),
              Format(scenario.sensors.camera.black_level_dn).c_str());
  std::printf("  wrote %s (estimator.features.brand.dark_noise_intensity)\n", out_path.c_str());
  return kExitSuccess;
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, int& exit_code) {
  CLI::App* calibrate = app.add_subcommand("calibrate", "Calibrations measured in simulation");
  calibrate->require_subcommand(1);
  CLI::App* command = calibrate->add_subcommand(
      "dark-noise", "Measure I_DN: mean intensity of camera frames rendered with the lights off");
  auto scenario_path = std::make_shared<std::string>();
  auto out_path = std::make_shared<std::string>("dark_noise.yaml");
  auto frames = std::make_shared<int>(20);
  command->add_option("scenario", *scenario_path, "Scenario YAML file")->required();
  command->add_option("--frames", *frames, "Dark frames to average, at the camera rate")
      ->check(CLI::Range(1, 100000));
  command->add_option("--out", *out_path,
                      "Where to write I_DN (a scenario fragment setting "
                      "estimator.features.brand.dark_noise_intensity)");
  command->callback([=, &exit_code] {
    exit_code = RunReportingErrors("dve calibrate dark-noise", *scenario_path,
                                   [&] { return RunDarkNoise(*scenario_path, *frames, *out_path); });
  });
}

}  // namespace dve::cli
