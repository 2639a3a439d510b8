#include "sim/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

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
    : model_(model.model()),
      data_(model.data()),
      config_(config),
      egl_(std::make_unique<EglContext>()) {
  mjModel* m = model_;
  camera_id_ = model.RequireId(mjOBJ_CAMERA, config.camera);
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
  try {
    egl_->MakeCurrent();  // MuJoCo frees its GL objects in the current context
    mjr_freeContext(&context_);
  } catch (const EglError&) {
    // The context is gone; its GL objects went with it.
  }
  mjv_freeScene(&scene_);
}

RgbdFrame Renderer::Render() {
  egl_->MakeCurrent();
  const int w = config_.width_px;
  const int h = config_.height_px;
  const mjrRect viewport = {0, 0, w, h};
  // Bind our framebuffer each frame: another MuJoCo context on the same GL context (a second
  // renderer, the benchmark's bare loop) leaves its own bound.
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjv_updateScene(model_, data_, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb_.data(), depth_.data(), viewport, &context_);

  RgbdFrame frame;
  frame.t = SecondsToNs(data_->time);
  frame.intrinsics = intrinsics_;
  // OpenGL rows run bottom-up, OpenCV's top-down; MuJoCo gives RGB, OpenCV wants BGR.
  const cv::Mat rgb_bottom_up(h, w, CV_8UC3, rgb_.data());
  cv::cvtColor(rgb_bottom_up, frame.color, cv::COLOR_RGB2BGR);
  cv::flip(frame.color, frame.color, 0);
  // Depth buffer value d in [0, 1] -> planar z [m]; d = 1 is the cleared far plane (no hit).
  // In float: the conversion's rounding (6e-8 relative to 1 in 1 - d * ratio) equals the 24-bit
  // buffer's own quantisation, 0.1 mm at 10 m.
  frame.depth.create(h, w, CV_32FC1);
  const float near = static_cast<float>(near_m_);
  const float ratio = static_cast<float>(1.0 - near_m_ / far_m_);
  for (int row = 0; row < h; ++row) {
    const float* d = depth_.data() + static_cast<std::size_t>(h - 1 - row) * w;
    float* z = frame.depth.ptr<float>(row);
    for (int col = 0; col < w; ++col) {
      z[col] = d[col] < 1.0f ? near / (1.0f - d[col] * ratio) : 0.0f;
    }
  }
  return frame;
}

}  // namespace dve
