#include "tools/feature_eval/rendered_world.h"

namespace dve {

RenderedWorld::RenderedWorld(const Scenario& scenario)
    : plant_(LoadPlantAtStart(scenario)),
      camera_(std::make_unique<OnboardCamera>(plant_, scenario.render, scenario.world.lighting)) {}

RenderedView RenderedWorld::Render(const Eigen::Vector3d& p_WB, double yaw_rad,
                                   const LightingConfig& light) {
  plant_.Reset(p_WB, Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ())));
  camera_->SetLighting(light);
  RenderedView view;
  view.frame = camera_->Render();
  view.render_bgr = view.frame.color;
  view.light_level = camera_->light_level();
  view.frame.color.convertTo(view.frame.color, CV_8UC3, view.light_level);
  view.X_WC = camera_->X_WC();
  return view;
}

}  // namespace dve
