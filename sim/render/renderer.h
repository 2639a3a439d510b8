#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "estimator/core/measurements.h"
#include "sim/physics/mujoco_model.h"
#include "sim/render/egl_context.h"
#include "sim/scenario/render_config.h"

/// Offscreen RGB + metric depth rendering of a MuJoCo camera through EGL.
///
/// Output (RgbdFrame, estimator/core/measurements.h): colour CV_8UC3 BGR and depth CV_32FC1,
/// planar Z along the optical axis in metres (0 where nothing was hit within far_m), registered
/// pixel for pixel, row 0 at the top, in the OpenCV optical frame C of the camera (x right,
/// y down, z forward; Plant::CameraPose gives X_WC). Intrinsics: square pixels, centred
/// principal point, fx = fy = (height / 2) / tan(fov_y / 2), cx = (width - 1) / 2,
/// cy = (height - 1) / 2 (pixel centres at integers).
///
/// MuJoCo 2.2.2 details handled here (research: evaluation_mpc_rendering_slurm.md 5): the
/// offscreen buffer size and multisampling are model fields set before the GL context is made
/// (multisampling off, so depth is never blended across edges); the clip planes are
/// vis.map.znear/zfar times stat.extent, set so that they equal near_m / far_m; the depth buffer
/// value d in [0, 1] becomes z = near / (1 - d (1 - near / far)); rows come bottom-up.
namespace dve {

class Renderer {
 public:
  /// Prepares rendering of `config.camera` in `model`, whose mjModel and mjData must outlive the
  /// renderer (moving the MujocoModel, or the Plant that holds it, is fine). Creates
  /// (and makes current) its own EGL context. Changes the model's visual settings (buffer size,
  /// clip planes, multisampling) and the camera's fovy to match `config`; the camera pitch is
  /// the plant's business (Plant::SetCameraPitch). Throws EglError, MujocoError.
  Renderer(MujocoModel& model, const RenderConfig& config);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the model's present state (call after the plant's step). The frame's t is
  /// MuJoCo's time in ns (the plant derives it from its tick count).
  RgbdFrame Render();

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  EglContext& egl() { return *egl_; }
  /// Clip planes actually used [m].
  double near_m() const { return near_m_; }
  double far_m() const { return far_m_; }

 private:
  mjModel* model_;
  mjData* data_;
  RenderConfig config_;
  std::unique_ptr<EglContext> egl_;
  int camera_id_ = -1;
  CameraIntrinsics intrinsics_;
  double near_m_ = 0.0;
  double far_m_ = 0.0;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  std::vector<unsigned char> rgb_;
  std::vector<float> depth_;
};

/// Sets `model`'s offscreen size, clip planes, multisampling and `camera_id`'s fovy as the
/// Renderer does; exposed so that the render benchmark's bare loop draws the same scene.
void ConfigureModelForRendering(mjModel* model, int camera_id, const RenderConfig& config);

/// The intrinsics of a render of `config` (see Renderer).
CameraIntrinsics IntrinsicsFor(const RenderConfig& config);

}  // namespace dve
