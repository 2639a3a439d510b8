#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "estimator/core/measurements.h"
#include "sim/physics/plant.h"
#include "sim/render/lighting.h"
#include "sim/render/renderer.h"
#include "sim/scenario/render_config.h"
#include "sim/scenario/world_config.h"

/// A scenario's world and vehicle, rendered from chosen vehicle poses under chosen light: the
/// source of the rendered frames (with true camera poses) that the front end is scored on.
namespace dve {

struct RenderedView {
  RgbdFrame frame;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< true pose of the optical frame C
};

class RenderedWorld {
 public:
  /// Loads world.model + world.vehicle (repository-relative paths allowed) and prepares the
  /// renderer. Throws MujocoError, EglError, ConfigError.
  RenderedWorld(const WorldConfig& world, const RenderConfig& render);

  /// Renders with the vehicle level at p_WB [m], heading yaw_rad about W's z, under `light`.
  RenderedView Render(const Eigen::Vector3d& p_WB, double yaw_rad, const LightingConfig& light);

 private:
  std::string camera_;
  Plant plant_;
  LightingControl lighting_;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace dve
