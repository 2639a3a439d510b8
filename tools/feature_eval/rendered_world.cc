#include "tools/feature_eval/rendered_world.h"

#include <cmath>

namespace dve {

RenderedWorld::RenderedWorld(const WorldConfig& world, const RenderConfig& render)
    : camera_(render.camera),
      plant_(Plant::Load(WorldModelFiles(world),
                         1'000'000)),
      lighting_(plant_.mujoco().model()) {
  plant_.SetCameraPitch(render.camera, render.camera_pitch_deg * M_PI / 180.0);
  renderer_ = std::make_unique<Renderer>(plant_.mujoco(), render);
}

RenderedView RenderedWorld::Render(const Eigen::Vector3d& p_WB, double yaw_rad,
                                   const LightingConfig& light) {
  plant_.Reset(p_WB, Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ())));
  lighting_.Apply(light);
  RenderedView view;
  view.frame = renderer_->Render();
  view.X_WC = plant_.CameraPose(camera_);
  return view;
}

}  // namespace dve
