#pragma once

#include <memory>
#include <optional>

#include "estimator/core/measurements.h"
#include "estimator/filter/filter_config.h"
#include "sim/physics/plant.h"
#include "sim/random/random_stream.h"
#include "sim/render/onboard_camera.h"
#include "sim/scenario/scenario_config.h"
#include "sim/sensors/d435_depth.h"
#include "sim/sensors/imu_model.h"
#include "sim/sensors/low_light_camera.h"
#include "sim/sensors/motion_blur.h"

namespace dve {

/// What the vehicle's sensors produce for the estimator, from the plant's truth: the VN-100
/// model at the IMU site, and the onboard camera rendered, then passed through the low-light
/// camera model (with the light level the render leaves out) and the D435 depth model. Before
/// the camera model the render is smeared over the exposure and the rolling shutter's row
/// times (sensors.camera_timing, IntegrateExposure); frames are stamped late and dropped as
/// that section says. Each model draws from its own named stream of the scenario's root seed
/// ("imu", "camera", "depth", "camera_timing", and "depth_unit" for the D435 unit's static
/// errors), so a seed reproduces every sample.
class OnboardSensors {
 public:
  /// Sets up `plant`'s onboard camera (OnboardCamera: world.lighting, render.camera_pitch_deg);
  /// `plant` must outlive this. Throws ConfigError (key under world.lighting
  /// or sensors.*), MujocoError, EglError.
  OnboardSensors(const Scenario& scenario, Plant& plant);

  /// One IMU sample of the present truth.
  ImuReading SampleImu();

  /// One RGB-D frame of the present state: the render, then the sensor models; nothing when
  /// the frame is dropped (then nothing is rendered). `render_s` and `models_s`, when given,
  /// receive the wall time of each part [s].
  std::optional<RgbdFrame> CaptureRgbd(double* render_s = nullptr, double* models_s = nullptr);

  /// Mean grey level of the last colour image the estimator saw [8-bit DN].
  double last_mean_grey() const { return last_mean_grey_; }
  /// Mean grey level of the last render times the light level, before the camera model: the
  /// render as it would be with the light in it [8-bit DN].
  double last_render_mean_grey() const { return last_render_mean_grey_; }
  /// Planar depth of the last render, before the D435 model [m] (0 where none): the truth the
  /// track audit ties landmarks to.
  const cv::Mat& last_true_depth() const { return last_true_depth_; }
  /// Pose of the colour camera's optical frame C in W.
  Eigen::Isometry3d CameraPose() const { return onboard_camera_.X_WC(); }
  /// The vehicle model's mounting of the camera and the body in the IMU frame I (C and B in
  /// I), from the plant's present pose: the extrinsics an estimator of this vehicle is given.
  FilterExtrinsicsConfig Mounting() const;

 private:
  Plant& plant_;
  OnboardCamera onboard_camera_;
  LowLightCamera camera_;
  D435DepthModel depth_model_;
  ImuModel imu_;
  CameraTimingConfig timing_;
  double exposure_s_;
  RandomStream camera_stream_;
  RandomStream depth_stream_;
  RandomStream timing_stream_;
  cv::Mat exposed_;           // the smeared render; with camera_bgr_, reused between frames
  cv::Mat camera_bgr_;
  double last_mean_grey_ = 0.0;
  double last_render_mean_grey_ = 0.0;
  cv::Mat last_true_depth_;
};

}  // namespace dve
