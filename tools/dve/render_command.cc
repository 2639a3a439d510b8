// `dve render`: writes what the onboard camera sees in a scenario; `dve bench render`: the cost
// of one RGB + depth frame against the bare MuJoCo render loop.
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "sim/physics/plant.h"
#include "sim/render/depth_image.h"
#include "sim/render/lighting.h"
#include "sim/render/renderer.h"
#include "sim/output/atomic_file.h"
#include "sim/scenario/scenario_yaml.h"
#include "tools/dve/commands.h"
#include "tools/dve/png_file.h"
#include "tools/dve/sensor_scene.h"

namespace dve::cli {
namespace {

constexpr double kPreviewMaxDepthM = 8.0;  // the dark room's diagonal is 9 m

std::string Numbered(const std::string& stem, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06d.png", stem.c_str(), index);
  return name;
}

nlohmann::json PoseJson(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{"p", {X.translation().x(), X.translation().y(), X.translation().z()}},
          {"q_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

int RunRender(const std::string& scenario_path, const std::string& out_dir, int frames) {
  cv::setNumThreads(1);
  const Scenario scenario = LoadScenarioFile(scenario_path);
  SensorScene scene = MakeSensorScene(scenario, scenario.world.lighting);
  Plant& plant = *scene.plant;
  Renderer& renderer = scene.camera->renderer();
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path out(out_dir);
  WriteFileAtomically(out / "scenario.yaml", ScenarioToYaml(scenario));

  // Until the scenario has a trajectory, the vehicle hovers at its start pose under the hover
  // command, and frames are taken at the camera rate.
  const TimeNs camera_period = scenario.rates.camera_period_ns();
  const CameraIntrinsics& k = renderer.intrinsics();
  nlohmann::json index = {
      {"scenario", scenario.name},
      {"renderer", renderer.egl().renderer()},
      {"egl_platform", renderer.egl().platform()},
      {"light_level", scene.camera->light_level()},
      {"rgb_png", "the render, linear in the light, without the light level (camera model's photons)"},
      {"intrinsics",
       {{"width_px", k.width_px}, {"height_px", k.height_px}, {"fx", k.fx}, {"fy", k.fy},
        {"cx", k.cx}, {"cy", k.cy}}},
      {"depth_png", "uint16 millimetres, 0 = no return"},
      {"frames", nlohmann::json::array()}};
  for (int i = 0; i < frames; ++i) {
    scene.HoverUntil(i * camera_period);
    const RgbdFrame frame = scene.camera->Render();
    WritePng(out / Numbered("rgb", i), frame.color);
    WritePng(out / Numbered("depth", i), DepthToMillimetres(frame.depth));
    WritePng(out / Numbered("depth_preview", i), DepthPreview(frame.depth, kPreviewMaxDepthM));
    index["frames"].push_back({{"index", i},
                               {"t_ns", frame.t},
                               {"X_WC", PoseJson(plant.CameraPose(scenario.render.camera))},
                               {"X_WB", PoseJson(plant.Truth().X_WB())},
                               {"mean_grey", MeanGrey(frame.color)}});
  }
  // The index is written last: a folder without frames.json is an unfinished render.
  WriteFileAtomically(out / "frames.json", index.dump(2) + "\n");
  std::cout << "dve render: " << frames << " frame(s) of " << k.width_px << "x" << k.height_px
            << " from camera '" << scenario.render.camera << "' to " << out_dir << " ("
            << renderer.egl().renderer() << ", " << renderer.egl().platform()
            << "); depth preview range 0-" << kPreviewMaxDepthM << " m\n";
  return kExitSuccess;
}

// The bare MuJoCo loop the renderer is compared with: update the scene, render, read back
// colour and depth, nothing else. Same model, same camera, same GL context.
class BareRenderLoop {
 public:
  BareRenderLoop(MujocoModel& model, int camera_id, const RenderConfig& config)
      : model_(model), width_(config.width_px), height_(config.height_px),
        rgb_(3 * width_ * height_), depth_(width_ * height_) {
    mjv_defaultScene(&scene_);
    mjv_defaultCamera(&camera_);
    mjv_defaultOption(&option_);
    mjr_defaultContext(&context_);
    mjv_makeScene(model.model(), &scene_, 4000);
    mjr_makeContext(model.model(), &context_, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = camera_id;
    option_.geomgroup[3] = config.show_vehicle ? 1 : 0;
    scene_.flags[mjRND_SHADOW] = config.shadows ? 1 : 0;
  }
  ~BareRenderLoop() {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }
  void RenderOnce() {
    const mjrRect viewport = {0, 0, width_, height_};
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);  // as Renderer::Render: the two share a GL context
    mjv_updateScene(model_.model(), model_.data(), &option_, nullptr, &camera_, mjCAT_ALL,
                    &scene_);
    mjr_render(viewport, &scene_, &context_);
    mjr_readPixels(rgb_.data(), depth_.data(), viewport, &context_);
  }

 private:
  MujocoModel& model_;
  int width_, height_;
  std::vector<unsigned char> rgb_;
  std::vector<float> depth_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
};

int RunBenchRender(int frames, bool shadows) {
  cv::setNumThreads(1);
  Scenario scenario;  // defaults: the dark room, the hexarotor, 640 x 480, light scale 1
  scenario.render.shadows = shadows;
  scenario.Validate();
  SensorScene scene = MakeSensorScene(scenario, scenario.world.lighting);
  Renderer& renderer = scene.camera->renderer();
  MujocoModel& model = scene.plant->mujoco();
  renderer.egl().MakeCurrent();
  BareRenderLoop bare(model, model.RequireId(mjOBJ_CAMERA, scenario.render.camera),
                      scenario.render);

  using Clock = std::chrono::steady_clock;
  std::vector<double> ours_ms, bare_ms;
  double checksum = 0.0;  // keeps the frames observable
  for (int i = -3; i < frames; ++i) {  // three warm-up frames of each, not timed
    // Interleaved, so that drift in machine load affects both loops alike.
    const auto t0 = Clock::now();
    const RgbdFrame frame = renderer.Render();
    const auto t1 = Clock::now();
    renderer.egl().MakeCurrent();
    bare.RenderOnce();
    const auto t2 = Clock::now();
    checksum += frame.depth.at<float>(frame.depth.rows / 2, frame.depth.cols / 2);
    if (i < 0) continue;
    ours_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    bare_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
  // Medians: on a shared machine single frames stall now and then; the median ignores them.
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double ours = median(ours_ms);
  const double bare_median = median(bare_ms);
  const double ratio = ours / bare_median;
  constexpr double kTargetRatio = 1.3;
  std::printf("dve bench render: dark room, %dx%d RGB + depth, shadows %s, %d frames, %s\n",
              scenario.render.width_px, scenario.render.height_px, shadows ? "on" : "off",
              frames, renderer.egl().renderer().c_str());
  std::printf("  median ms per frame (min)\n");
  std::printf("  dve Renderer::Render            %8.2f ms (%.2f)\n", ours,
              *std::min_element(ours_ms.begin(), ours_ms.end()));
  std::printf("  bare mjr_render+mjr_readPixels  %8.2f ms (%.2f)\n", bare_median,
              *std::min_element(bare_ms.begin(), bare_ms.end()));
  std::printf("  ratio                           %8.3f (target <= %.1f): %s\n", ratio,
              kTargetRatio, ratio <= kTargetRatio ? "met" : "NOT met");
  std::printf("  (mean centre depth %.3f m)\n", checksum / (frames + 3));
  return ratio <= kTargetRatio ? kExitSuccess : kExitCriteriaFailed;
}

}  // namespace

void AddRenderCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "render", "Render the onboard camera's RGB, 16-bit depth (mm) and a depth preview as PNGs");
  auto scenario_path = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto frames = std::make_shared<int>(1);
  command->add_option("scenario", *scenario_path, "Scenario YAML file")->required();
  command->add_option("--out", *out_dir, "Output folder (created)")->required();
  command->add_option("--frames", *frames, "Frames to render, at the camera rate")
      ->check(CLI::Range(1, 100000));
  command->callback([=, &exit_code] {
    exit_code = RunReportingErrors("dve render", *scenario_path,
                                   [&] { return RunRender(*scenario_path, *out_dir, *frames); });
  });

  CLI::App* bench = BenchGroup(app).add_subcommand(
      "render", "ms per 640x480 RGB + depth frame of the dark room vs the bare MuJoCo loop");
  auto bench_frames = std::make_shared<int>(100);
  auto shadows = std::make_shared<bool>(false);
  bench->add_option("--frames", *bench_frames, "Timed frames of each loop")
      ->check(CLI::Range(1, 100000));
  bench->add_flag("--shadows", *shadows, "Render with shadow-casting lights");
  bench->callback([=, &exit_code] {
    try {
      exit_code = RunBenchRender(*bench_frames, *shadows);
    } catch (const std::exception& e) {
      std::cerr << "dve bench render: " << e.what() << "\n";
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace dve::cli
