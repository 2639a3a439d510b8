// `dve sensors`: one frame of a scenario through the sensor models, written as PNGs to look at:
// the render, the camera model at several illuminance scales, and the D435 depth model with a
// map of where its artefacts fell.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/random/random_stream.h"
#include "sim/render/depth_image.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/sensors/d435_depth.h"
#include "sim/sensors/low_light_camera.h"
#include "sim/sensors/motion_blur.h"
#include "tools/dve/commands.h"
#include "tools/dve/png_file.h"
#include "tools/dve/sensor_scene.h"

namespace dve::cli {
namespace {

constexpr double kPreviewMaxDepthM = 8.0;  // the dark room's diagonal is 9 m

struct FateStyle {
  DepthPixelFate fate;
  const char* name;
  cv::Vec3b bgr;
};

// Colours of the fate map; valid pixels are drawn as the noisy depth in grey.
const FateStyle kFates[] = {
    {DepthPixelFate::kValid, "valid", {0, 0, 0}},
    {DepthPixelFate::kNoReturn, "no return", {0, 0, 0}},
    {DepthPixelFate::kOutOfRange, "out of range", {255, 0, 0}},
    {DepthPixelFate::kLeftBand, "left band", {0, 255, 255}},
    {DepthPixelFate::kEdgeDropout, "edge dropout", {0, 0, 255}},
    {DepthPixelFate::kFlyingPixel, "flying pixel", {255, 0, 255}},
    {DepthPixelFate::kGrazingHole, "grazing hole", {0, 255, 0}},
    {DepthPixelFate::kOcclusionShadow, "shadow", {0, 128, 255}},
    {DepthPixelFate::kOutsideDepthView, "unseen", {128, 0, 128}},
};

cv::Mat FateMap(const cv::Mat& fate, const cv::Mat& depth) {
  cv::Mat map(fate.size(), CV_8UC3);
  for (int r = 0; r < fate.rows; ++r) {
    for (int c = 0; c < fate.cols; ++c) {
      const auto f = static_cast<DepthPixelFate>(fate.at<std::uint8_t>(r, c));
      cv::Vec3b colour = kFates[static_cast<int>(f)].bgr;
      if (f == DepthPixelFate::kValid) {
        const auto g = static_cast<std::uint8_t>(
            std::clamp(255.0 * (1.0 - depth.at<float>(r, c) / kPreviewMaxDepthM), 40.0, 255.0));
        colour = {g, g, g};
      }
      map.at<cv::Vec3b>(r, c) = colour;
    }
  }
  return map;
}

/// The onboard camera's twist for the vehicle at its start pose moving with v_WB_W [m/s] and
/// turning about the world's vertical at yaw_rate [rad/s].
CameraTwist StartPoseTwist(SensorScene& scene, const Eigen::Vector3d& v_WB_W, double yaw_rate) {
  const TruthState& truth = scene.plant->Truth();
  const Eigen::Vector3d w_WB_B = truth.q_WB.conjugate() * Eigen::Vector3d(0.0, 0.0, yaw_rate);
  return CameraTwistOnBody(truth.p_WB, truth.q_WB, v_WB_W, w_WB_B, scene.camera->X_WC());
}

int RunSensors(const std::string& scenario_path, const std::string& out_dir,
               const std::vector<double>& scales, const std::vector<double>& velocity,
               double yaw_rate_deg_s) {
  cv::setNumThreads(1);
  const Scenario scenario = LoadScenarioFile(scenario_path);
  SensorScene scene = MakeSensorScene(scenario, scenario.world.lighting);
  RgbdFrame frame = scene.camera->Render();
  // The exposure as a run integrates it (sensors.camera_timing), for the given motion.
  const CameraTimingConfig& timing = scenario.sensors.camera_timing;
  const ShutterTiming shutter{timing.SmearS(scenario.sensors.camera.exposure_s),
                              timing.row_readout_s};
  const Eigen::Vector3d v_WB_W(velocity[0], velocity[1], velocity[2]);
  cv::Mat exposed;
  IntegrateExposure(frame.color, frame.depth, frame.intrinsics,
                    StartPoseTwist(scene, v_WB_W, yaw_rate_deg_s * 3.14159265358979323846 / 180.0),
                    shutter, exposed);
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path out(out_dir);
  WritePng(out / "render.png", frame.color);
  std::printf("dve sensors: one %dx%d frame of '%s' to %s\n", frame.color.cols, frame.color.rows,
              scenario.name.c_str(), out_dir.c_str());
  std::printf("  render: mean grey %.2f (light level %g left out, in photons instead)\n",
              MeanGrey(frame.color), scene.camera->light_level());
  if (v_WB_W.norm() > 0.0 || yaw_rate_deg_s != 0.0) {
    WritePng(out / "render_exposed.png", exposed);
    std::printf("  exposed while moving at (%g, %g, %g) m/s, yaw rate %g deg/s -> "
                "render_exposed.png\n", v_WB_W.x(), v_WB_W.y(), v_WB_W.z(), yaw_rate_deg_s);
  }
  for (const double scale : scales) {
    CameraNoiseConfig config = scenario.sensors.camera;
    config.illuminance_scale = scale;
    const LowLightCamera camera(config, scene.camera->light_level());  // validates the scale
    RandomStream stream(scenario.seed, "camera");
    const CameraImage image = camera.Apply(exposed, stream);
    char name[64];
    std::snprintf(name, sizeof name, "camera_scale_%g.png", scale);
    WritePng(out / name, image.bgr);
    std::printf("  camera at illuminance scale %g: mean grey %.2f -> %s\n", scale,
                MeanGrey(image.bgr), name);
  }
  const D435DepthModel depth_model(scenario.sensors.depth, frame.intrinsics,
                                   RandomStream(scenario.seed, "depth_unit"));
  RandomStream depth_stream(scenario.seed, "depth");
  cv::Mat fate;
  const cv::Mat depth = depth_model.Apply(frame.depth, frame.intrinsics, depth_stream, &fate);
  WritePng(out / "depth_true_preview.png", DepthPreview(frame.depth, kPreviewMaxDepthM));
  WritePng(out / "depth_noisy_preview.png", DepthPreview(depth, kPreviewMaxDepthM));
  WritePng(out / "depth_noisy.png", DepthToMillimetres(depth));
  WritePng(out / "depth_fate.png", FateMap(fate, depth));
  std::printf("  depth: noisy preview, 16-bit mm and fate map (grey valid, black no return, "
              "blue out of range, yellow left band, red edge dropout, magenta flying pixel, "
              "green grazing hole, orange occlusion shadow, purple unseen by the left imager)\n");
  for (const FateStyle& style : kFates) {
    std::printf("    %-13s %6d px\n", style.name,
                cv::countNonZero(fate == static_cast<int>(style.fate)));
  }
  return kExitSuccess;
}

}  // namespace

void AddSensorsCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "sensors", "Write one frame through the camera and depth models as PNGs, to look at");
  auto scenario_path = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto scales = std::make_shared<std::vector<double>>(std::vector<double>{1.0, 0.1, 0.01});
  command->add_option("scenario", *scenario_path, "Scenario YAML file")->required();
  command->add_option("--out", *out_dir, "Output folder (created)")->required();
  command->add_option("--illuminance-scales", *scales,
                      "Camera illuminance scales to write (overrides sensors.camera)")
      ->delimiter(',');
  auto velocity = std::make_shared<std::vector<double>>(std::vector<double>{0.0, 0.0, 0.0});
  auto yaw_rate = std::make_shared<double>(0.0);
  command->add_option("--velocity", *velocity,
                      "The vehicle's velocity in W during the exposure, X,Y,Z [m/s] (motion blur "
                      "and rolling shutter, as sensors.camera_timing sets them; default at rest)")
      ->delimiter(',')
      ->expected(3);
  command->add_option("--yaw-rate", *yaw_rate,
                      "The vehicle's turn rate about the vertical during the exposure [deg/s]");
  command->callback([=, &exit_code] {
    exit_code = RunReportingErrors("dve sensors", *scenario_path, [&] {
      return RunSensors(*scenario_path, *out_dir, *scales, *velocity, *yaw_rate);
    });
  });
}

}  // namespace dve::cli
