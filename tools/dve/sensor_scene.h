#pragma once

#include <memory>

#include "sim/physics/plant.h"
#include "sim/render/onboard_camera.h"
#include "sim/scenario/scenario_config.h"

namespace dve::cli {

/// A scenario's vehicle held at its start pose in its world, lit by `lighting`, with its
/// onboard camera: what `dve calibrate dark-noise`, `dve sensors` and `dve render` look
/// through.
struct SensorScene {
  std::unique_ptr<Plant> plant;
  std::unique_ptr<OnboardCamera> camera;

  /// Steps the plant under the hover command until its clock reaches `t_ns`.
  void HoverUntil(TimeNs t_ns);
};

/// Throws ConfigError (key under world.lighting), MujocoError, EglError.
SensorScene MakeSensorScene(const Scenario& scenario, const LightingConfig& lighting);

/// `lighting` with every light, the headlight, the ambient and the onboard light off.
LightingConfig LightsOff(LightingConfig lighting);

}  // namespace dve::cli
