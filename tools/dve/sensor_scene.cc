#include "tools/dve/sensor_scene.h"

#include <Eigen/Geometry>

#include "sim/scenario/world_config.h"

namespace dve::cli {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

void SensorScene::HoverUntil(TimeNs t_ns) {
  const Eigen::VectorXd hover =
      Eigen::VectorXd::Constant(plant->RotorCount(), plant->HoverThrustN());
  while (plant->time_ns() < t_ns) {
    plant->SetRotorCommands(hover);
    plant->Step();
  }
}

SensorScene MakeSensorScene(const Scenario& scenario, const LightingConfig& lighting) {
  SensorScene scene;
  const WorldConfig& world = scenario.world;
  scene.plant = std::make_unique<Plant>(
      Plant::Load(WorldModelFiles(world),
                  scenario.rates.physics_period_ns()));
  scene.plant->Reset(world.start_p_WB,
                     Eigen::Quaterniond(Eigen::AngleAxisd(world.start_yaw_deg * kDegToRad,
                                                          Eigen::Vector3d::UnitZ())));
  scene.plant->SetCameraPitch(scenario.render.camera,
                              scenario.render.camera_pitch_deg * kDegToRad);
  scene.lighting = std::make_unique<LightingControl>(scene.plant->mujoco().model());
  try {
    scene.lighting->Apply(lighting);
  } catch (const ConfigError& e) {
    throw ConfigError("world.lighting." + e.key_path(), e.problem());
  }
  scene.renderer = std::make_unique<Renderer>(scene.plant->mujoco(), scenario.render);
  return scene;
}

LightingConfig LightsOff(LightingConfig lighting) {
  lighting.light_scale = 0.0;  // multiplies every light, the headlight and the ambient
  lighting.onboard_light.enabled = false;
  return lighting;
}

}  // namespace dve::cli
