#include "sim/loop/onboard_sensors.h"

#include "estimator/core/so3.h"
#include "sim/loop/wall_time.h"
#include "sim/render/depth_image.h"

namespace dve {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

double Degrees(double rad) { return rad / kDegToRad; }

}  // namespace

OnboardSensors::OnboardSensors(const Scenario& scenario, Plant& plant)
    : plant_(plant),
      onboard_camera_(plant, scenario.render, scenario.world.lighting),
      camera_(scenario.sensors.camera, onboard_camera_.light_level()),
      depth_model_(scenario.sensors.depth, IntrinsicsFor(scenario.render),
                   RandomStream(scenario.seed, "depth_unit")),
      imu_(scenario.sensors.imu, scenario.rates.imu_hz, RandomStream(scenario.seed, "imu")),
      camera_stream_(scenario.seed, "camera"),
      depth_stream_(scenario.seed, "depth") {}

ImuReading OnboardSensors::SampleImu() {
  const TruthState& truth = plant_.Truth();
  ImuSiteTruth site;
  site.t = truth.t;
  site.q_WI = truth.q_WI;
  site.w_WI_I = truth.w_WI_I;
  site.a_WI_W = truth.a_WI_W;
  return imu_.Sample(site);
}

FilterExtrinsicsConfig OnboardSensors::Mounting() const {
  const TruthState& truth = plant_.Truth();
  const Eigen::Isometry3d X_WC = CameraPose();
  const Eigen::Matrix3d R_IW = truth.q_WI.conjugate().toRotationMatrix();
  FilterExtrinsicsConfig e;
  e.p_IC_m = R_IW * (X_WC.translation() - truth.p_WI);
  e.rpy_IC_deg = so3::ToRollPitchYaw(Eigen::Quaterniond(R_IW * X_WC.linear())).unaryExpr(&Degrees);
  e.p_IB_m = R_IW * (truth.p_WB - truth.p_WI);
  e.rpy_IB_deg =
      so3::ToRollPitchYaw(Eigen::Quaterniond(R_IW * truth.q_WB.toRotationMatrix()))
          .unaryExpr(&Degrees);
  return e;
}

RgbdFrame OnboardSensors::CaptureRgbd(double* render_s, double* models_s) {
  auto start = WallClock::now();
  const RgbdFrame rendered = onboard_camera_.Render();
  if (render_s) *render_s = SecondsSince(start);
  start = WallClock::now();
  camera_.Apply(rendered.color, camera_stream_, camera_image_);
  RgbdFrame frame;
  frame.t = rendered.t;
  frame.intrinsics = rendered.intrinsics;
  frame.color = camera_image_.bgr;
  depth_model_.Apply(rendered.depth, rendered.intrinsics, depth_stream_, frame.depth, nullptr);
  if (models_s) *models_s = SecondsSince(start);
  last_render_mean_grey_ = MeanGrey(rendered.color) * onboard_camera_.light_level();
  rendered.depth.copyTo(last_true_depth_);
  last_mean_grey_ = MeanGrey(frame.color);
  return frame;
}

}  // namespace dve
