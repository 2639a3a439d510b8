#include "sim/loop/onboard_sensors.h"

#include "sim/loop/wall_time.h"
#include "sim/render/depth_image.h"

namespace dve {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

}  // namespace

OnboardSensors::OnboardSensors(const Scenario& scenario, Plant& plant)
    : scenario_(scenario),
      plant_(plant),
      camera_(scenario.sensors.camera),
      depth_model_(scenario.sensors.depth),
      imu_(scenario.sensors.imu, scenario.rates.imu_hz, RandomStream(scenario.seed, "imu")),
      camera_stream_(scenario.seed, "camera"),
      depth_stream_(scenario.seed, "depth") {
  plant_.SetCameraPitch(scenario.render.camera, scenario.render.camera_pitch_deg * kDegToRad);
  lighting_ = std::make_unique<LightingControl>(plant_.mujoco().model());
  try {
    lighting_->Apply(scenario.world.lighting);
  } catch (const ConfigError& e) {
    throw ConfigError("world.lighting." + e.key_path(), e.problem());
  }
  renderer_ = std::make_unique<Renderer>(plant_.mujoco(), scenario.render);
}

ImuReading OnboardSensors::SampleImu() {
  const TruthState& truth = plant_.Truth();
  ImuSiteTruth site;
  site.t = truth.t;
  site.q_WI = truth.q_WI;
  site.w_WI_I = truth.w_WI_I;
  site.a_WI_W = truth.a_WI_W;
  return imu_.Sample(site);
}

RgbdFrame OnboardSensors::CaptureRgbd(double* render_s, double* models_s) {
  auto start = WallClock::now();
  const RgbdFrame rendered = renderer_->Render();
  if (render_s) *render_s = SecondsSince(start);
  start = WallClock::now();
  camera_.Apply(rendered.color, camera_stream_, camera_image_);
  RgbdFrame frame;
  frame.t = rendered.t;
  frame.intrinsics = rendered.intrinsics;
  frame.color = camera_image_.bgr;
  depth_model_.Apply(rendered.depth, rendered.intrinsics, depth_stream_, frame.depth, nullptr);
  if (models_s) *models_s = SecondsSince(start);
  last_render_mean_grey_ = MeanGrey(rendered.color);
  rendered.depth.copyTo(last_true_depth_);
  last_mean_grey_ = MeanGrey(frame.color);
  return frame;
}

Eigen::Isometry3d OnboardSensors::CameraPose() const {
  return plant_.CameraPose(scenario_.render.camera);
}

}  // namespace dve
