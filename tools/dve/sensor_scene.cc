#include "tools/dve/sensor_scene.h"

namespace dve::cli {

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
  scene.plant = std::make_unique<Plant>(LoadPlantAtStart(scenario));
  scene.camera = std::make_unique<OnboardCamera>(*scene.plant, scenario.render, lighting);
  return scene;
}

LightingConfig LightsOff(LightingConfig lighting) {
  lighting.light_scale = 0.0;  // multiplies every light, the headlight and the ambient
  lighting.onboard_light.enabled = false;
  return lighting;
}

}  // namespace dve::cli
