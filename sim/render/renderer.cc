#include "sim/render/renderer.h"

#include <algorithm>
#include <cmath>

namespace dve {

CameraIntrinsics IntrinsicsFor(const RenderConfig& config) {
  CameraIntrinsics k;
  k.width_px = config.width_px;
  k.height_px = config.height_px;
  k.fx = k.fy = 0.5 * config.height_px / std::tan(0.5 * config.fov_y_deg * M_PI / 180.0);
  k.cx = 0.5 * (config.width_px - 1);
  k.cy = 0.5 * (config.height_px - 1);
  return k;
}

void ConfigureModelForRendering(mjModel* m, int camera_id, const RenderConfig& config) {
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, config.width_px);
  m->vis.global.offheight = std::max(m->vis.global.offheight, config.height_px);
  m->vis.quality.offsamples = 0;
  const double extent = m->stat.extent;
  m->vis.map.znear = static_cast<float>(config.near_m / extent);
  m->vis.map.zfar = static_cast<float>(config.far_m / extent);
  m->cam_fovy[camera_id] = config.fov_y_deg;
}

Renderer::Renderer(MujocoModel& model, const RenderConfig& config)
    : model_(model), config_(config), egl_(std::make_unique<EglContext>()) {
  mjModel* m = model_.model();
  camera_id_ = model_.RequireId(mjOBJ_CAMERA, config.camera);
  ConfigureModelForRendering(m, camera_id_, config);
  // MuJoCo's near/far are float fields times the extent: use what it will actually use.
  near_m_ = static_cast<double>(m->vis.map.znear) * m->stat.extent;
  far_m_ = static_cast<double>(m->vis.map.zfar) * m->stat.extent;
  intrinsics_ = IntrinsicsFor(config);

  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(m, &scene_, 4000);
  mjr_makeContext(m, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw EglError("MuJoCo could not select its offscreen framebuffer on " + egl_->renderer());
  }
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera_id_;
  option_.geomgroup[3] = config.show_vehicle ? 1 : 0;
  scene_.flags[mjRND_SHADOW] = config.shadows ? 1 : 0;
  rgb_.resize(3 * static_cast<std::size_t>(config.width_px) * config.height_px);
  depth_.resize(static_cast<std::size_t>(config.width_px) * config.height_px);
}

Renderer::~Renderer() {
  egl_->MakeCurrent();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

RgbdFrame Renderer::Render() {
  egl_->MakeCurrent();
  const int w = config_.width_px;
  const int h = config_.height_px;
  const mjrRect viewport = {0, 0, w, h};
  mjv_updateScene(model_.model(), model_.data(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb_.data(), depth_.data(), viewport, &context_);

  RgbdFrame frame;
  frame.t = SecondsToNs(model_.data()->time);
  frame.intrinsics = intrinsics_;
  frame.color.create(h, w, CV_8UC3);
  frame.depth.create(h, w, CV_32FC1);
  // In double: at 10 m, 1 - d * ratio is about near / z = 0.005, and float would lose 1e-5 of it.
  const double ratio = 1.0 - near_m_ / far_m_;
  for (int row = 0; row < h; ++row) {
    // OpenGL rows run bottom-up; OpenCV's top-down.
    const unsigned char* rgb = rgb_.data() + 3 * static_cast<std::size_t>(h - 1 - row) * w;
    const float* buffer_depth = depth_.data() + static_cast<std::size_t>(h - 1 - row) * w;
    unsigned char* bgr = frame.color.ptr<unsigned char>(row);
    float* z = frame.depth.ptr<float>(row);
    for (int col = 0; col < w; ++col) {
      bgr[3 * col + 0] = rgb[3 * col + 2];
      bgr[3 * col + 1] = rgb[3 * col + 1];
      bgr[3 * col + 2] = rgb[3 * col + 0];
      const float d = buffer_depth[col];
      z[col] = d >= 1.0f ? 0.0f : static_cast<float>(near_m_ / (1.0 - d * ratio));
    }
  }
  return frame;
}

}  // namespace dve
