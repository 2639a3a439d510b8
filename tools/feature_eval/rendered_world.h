#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "estimator/core/measurements.h"
#include "sim/physics/plant.h"
#include "sim/render/onboard_camera.h"
#include "sim/scenario/scenario_config.h"

/// A scenario's world and vehicle, rendered from chosen vehicle poses under chosen light: the
/// source of the rendered frames (with true camera poses) that the front end is scored on.
namespace dve {

struct RenderedView {
  /// Noise-free: the render times the light level, as MuJoCo would render it dimmed (up to
  /// rounding), and the true depth.
  RgbdFrame frame;
  /// The render without the light level, and that level: what a camera model takes
  /// (sim/sensors/low_light_camera.h).
  cv::Mat render_bgr;
  double light_level = 1.0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< true pose of the optical frame C
};

class RenderedWorld {
 public:
  /// Loads the scenario's world and vehicle and sets up its onboard camera. Throws
  /// MujocoError, EglError, ConfigError.
  explicit RenderedWorld(const Scenario& scenario);

  /// Renders with the vehicle level at p_WB [m], heading yaw_rad about W's z, under `light`.
  RenderedView Render(const Eigen::Vector3d& p_WB, double yaw_rad, const LightingConfig& light);

 private:
  Plant plant_;
  std::unique_ptr<OnboardCamera> camera_;
};

}  // namespace dve
