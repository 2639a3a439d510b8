#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "estimator/core/measurements.h"
#include "sim/physics/plant.h"
#include "sim/render/lighting.h"
#include "sim/render/renderer.h"
#include "sim/scenario/render_config.h"
#include "sim/scenario/scenario_config.h"
#include "sim/scenario/world_config.h"

/// The vehicle's onboard camera, set up in one place for everything that renders it: the run
/// loop, `dve render`, `dve sensors`, `dve calibrate` and the feature evaluation.
namespace dve {

/// The scenario's world and vehicle at its physics rate, at rest at world.start_p_WB with
/// heading world.start_yaw_deg. Throws MujocoError.
Plant LoadPlantAtStart(const Scenario& scenario);

/// Camera mount, lighting and renderer of one plant's onboard camera.
///
/// The render leaves out world.lighting.light_scale, the factor that dims every light: it is
/// rendered at 1 and returned as light_level(), which the camera model puts into photons
/// (LowLightCamera). Dimming in the 8-bit render would quantise the dark end away (at 2 % a
/// render holds codes 0-5). Everything relative stays in the render: a light's own scale, the
/// onboard light, the headlight and the ambient; MuJoCo's lighting is linear in all of them.
class OnboardCamera {
 public:
  /// Tilts `render.camera` by render.camera_pitch_deg, lights the model with `lighting` and
  /// opens the renderer; `plant` must outlive this. Throws ConfigError (key under
  /// world.lighting), MujocoError, EglError.
  OnboardCamera(Plant& plant, const RenderConfig& render, const LightingConfig& lighting);

  /// Lights the model anew (ConfigError keys under world.lighting).
  void SetLighting(const LightingConfig& lighting);

  /// Renders the plant's present state (light level left out).
  RgbdFrame Render() { return renderer_->Render(); }

  /// The light factor the render leaves out, for the camera model's photons.
  double light_level() const { return light_level_; }
  /// Pose of the camera's optical frame C in W.
  Eigen::Isometry3d X_WC() const { return plant_.CameraPose(camera_); }
  Renderer& renderer() { return *renderer_; }

 private:
  Plant& plant_;
  std::string camera_;
  LightingControl lighting_;
  std::unique_ptr<Renderer> renderer_;
  double light_level_ = 1.0;
};

}  // namespace dve
