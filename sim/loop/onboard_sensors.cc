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
      timing_(scenario.sensors.camera_timing),
      exposure_s_(scenario.sensors.camera.exposure_s),
      camera_stream_(scenario.seed, "camera"),
      depth_stream_(scenario.seed, "depth"),
      timing_stream_(scenario.seed, "camera_timing") {}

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

std::optional<RgbdFrame> OnboardSensors::CaptureRgbd(double* render_s, double* models_s) {
  // Two draws a frame, whatever the settings, so that one setting does not shift the other.
  const bool dropped = timing_stream_.Uniform01() < timing_.drop_probability;
  const double delay_s =
      timing_.time_offset_s + timing_.timestamp_jitter_s * timing_stream_.Uniform01();
  if (dropped) return std::nullopt;
  auto start = WallClock::now();
  const RgbdFrame rendered = onboard_camera_.Render();
  if (render_s) *render_s = SecondsSince(start);
  start = WallClock::now();
  const cv::Mat* exposed = &rendered.color;
  if (timing_.motion_blur || timing_.row_readout_s > 0.0) {
    const TruthState& truth = plant_.Truth();
    const ShutterTiming shutter{timing_.SmearS(exposure_s_), timing_.row_readout_s};
    IntegrateExposure(rendered.color, rendered.depth, rendered.intrinsics,
                      CameraTwistOnBody(truth.p_WB, truth.q_WB, truth.v_WB_W, truth.w_WB_B,
                                        onboard_camera_.X_WC()),
                      shutter, exposed_);
    exposed = &exposed_;
  }
  camera_.ApplyShown(*exposed, camera_stream_, camera_bgr_);
  RgbdFrame frame;
  frame.t = rendered.t + SecondsToNs(delay_s);
  frame.intrinsics = rendered.intrinsics;
  frame.color = camera_bgr_;
  depth_model_.Apply(rendered.depth, rendered.intrinsics, depth_stream_, frame.depth, nullptr);
  if (models_s) *models_s = SecondsSince(start);
  last_render_mean_grey_ = MeanGrey(rendered.color) * onboard_camera_.light_level();
  rendered.depth.copyTo(last_true_depth_);
  last_mean_grey_ = MeanGrey(frame.color);
  return frame;
}

}  // namespace dve
