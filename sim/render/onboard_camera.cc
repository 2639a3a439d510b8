#include "sim/render/onboard_camera.h"

#include <cmath>

namespace dve {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

}  // namespace

Plant LoadPlantAtStart(const Scenario& scenario) {
  const WorldConfig& world = scenario.world;
  Plant plant = Plant::Load(WorldModelFiles(world), scenario.rates.physics_period_ns());
  plant.Reset(world.start_p_WB, Eigen::Quaterniond(Eigen::AngleAxisd(
                                    world.start_yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ())));
  return plant;
}

OnboardCamera::OnboardCamera(Plant& plant, const RenderConfig& render,
                             const LightingConfig& lighting)
    : plant_(plant), camera_(render.camera), lighting_(plant.mujoco().model()) {
  plant_.SetCameraPitch(render.camera, render.camera_pitch_deg * kDegToRad);
  SetLighting(lighting);
  renderer_ = std::make_unique<Renderer>(plant_.mujoco(), render);
}

void OnboardCamera::SetLighting(const LightingConfig& lighting) {
  LightingConfig relative = lighting;
  relative.light_scale = 1.0;  // into photons instead (light_level)
  try {
    lighting_.Apply(relative);
  } catch (const ConfigError& e) {
    throw ConfigError("world.lighting." + e.key_path(), e.problem());
  }
  light_level_ = lighting.light_scale;
}

}  // namespace dve
