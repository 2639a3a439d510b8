#include "sim/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "sim/physics/plant.h"
#include "sim/render/lighting.h"

namespace dve {
namespace {

/// Mean grey level [0, 255] of a BGR image.
double MeanIntensity(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return cv::mean(grey)[0];
}

// A camera at the origin looking along world +x (G: x = -y_W, y = +z_W), as the vehicle's D435.
std::string SceneXml(const std::string& bodies, const std::string& lights = "") {
  return "<mujoco><visual><headlight active='0'/></visual><worldbody>" + lights +
         "<camera name='cam' pos='0 0 0' xyaxes='0 -1 0 0 0 1' fovy='45'/>" + bodies +
         "</worldbody></mujoco>";
}

RenderConfig Config() {
  RenderConfig config;
  config.camera = "cam";
  return config;
}

TEST(RendererTest, DefaultIntrinsicsAreTheD435ColourCamera) {
  const CameraIntrinsics k = IntrinsicsFor(RenderConfig());
  EXPECT_EQ(k.width_px, 640);
  EXPECT_EQ(k.height_px, 480);
  EXPECT_NEAR(k.fx, 615.0, 0.1);  // fov_y_deg 42.64 is 2 atan(240 / 615), rounded to 0.01 deg
  EXPECT_EQ(k.fx, k.fy);
  EXPECT_EQ(k.cx, 319.5);
  EXPECT_EQ(k.cy, 239.5);
}

TEST(RendererTest, FrontoParallelPlaneAtTwoMetres) {
  MujocoModel model = MujocoModel::FromXmlText(
      SceneXml("<geom type='box' pos='2.1 0 0' size='0.1 5 5'/>"), "plane_at_2m");
  Renderer renderer(model, Config());
  const RgbdFrame frame = renderer.Render();
  ASSERT_EQ(frame.depth.type(), CV_32FC1);
  ASSERT_EQ(frame.color.type(), CV_8UC3);
  ASSERT_EQ(frame.depth.size(), cv::Size(640, 480));
  // Issue: 2.000 m +/- 2 mm at the centre. 24-bit depth with near 0.05 m quantises to
  // z^2 / near * 2^-24 = 5e-6 m at 2 m, so 2 mm is a loose bound for any correct conversion.
  EXPECT_NEAR(frame.depth.at<float>(240, 320), 2.0f, 0.002f);
  double worst = 0.0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) worst = std::max(worst, std::fabs(frame.depth.at<float>(v, u) - 2.0));
  }
  EXPECT_LT(worst, 0.002);  // planar z, not ray length: constant over a fronto-parallel plane
}

TEST(RendererTest, TiltedPlaneAgreesWithThePinholeModelEverywhere) {
  // A plane through (2.5, 0, 0) turned 35 deg about z and tilted 20 deg about y.
  MujocoModel model = MujocoModel::FromXmlText(
      SceneXml("<geom type='box' pos='2.5 0 0' size='0.01 8 8' euler='0 20 35'/>"), "tilted");
  Renderer renderer(model, Config());
  const RgbdFrame frame = renderer.Render();
  const CameraIntrinsics& k = frame.intrinsics;
  // The face towards the camera, in C: normal n_C and offset c with n_C . p_C = c.
  const int geom = 0;
  const Eigen::Isometry3d X_WC = OpticalCameraPose(model, model.RequireId(mjOBJ_CAMERA, "cam"));
  const Eigen::Matrix3d R_WG =
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(model.data()->geom_xmat);
  const Eigen::Vector3d n_W = R_WG.col(0);  // box local x is the thin axis
  const Eigen::Vector3d face_W = Eigen::Vector3d(model.data()->geom_xpos + 3 * geom) - 0.01 * n_W;
  const Eigen::Vector3d n_C = X_WC.linear().transpose() * n_W;
  const double c = n_C.dot(X_WC.inverse() * face_W);
  double worst_relative = 0.0;
  int checked = 0;
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const double z_expected = c / n_C.dot(ray);
      const double z = frame.depth.at<float>(v, u);
      ASSERT_GT(z, 0.0) << u << "," << v;
      worst_relative = std::max(worst_relative, std::fabs(z - z_expected) / z_expected);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 640 * 480);
  // Issue: 0.5 % per pixel. Rasterisation samples the pixel centre, which is what the model
  // uses; a half-pixel shift or a flipped axis would show errors of several per cent here.
  EXPECT_LT(worst_relative, 0.005);
}

struct Centroid {
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  int pixels = 0;
};

Centroid CentroidOf(const cv::Mat& mask) {
  Centroid c;
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      if (mask.at<unsigned char>(v, u) == 0) continue;
      c.uv += Eigen::Vector2d(u, v);
      ++c.pixels;
    }
  }
  if (c.pixels > 0) c.uv /= c.pixels;
  return c;
}

TEST(RendererTest, MarkerLandsOnItsPinholeProjection) {
  // A red, self-lit ball in an otherwise empty scene: depth is valid only on the ball.
  MujocoModel model = MujocoModel::FromXmlText(
      SceneXml("<geom name='marker' type='sphere' size='0.03' pos='2.5 -0.5 -0.3' "
               "rgba='1 0 0 1' material='glow'/>")
          .insert(8, "<asset><material name='glow' emission='1' rgba='1 0 0 1'/></asset>"),
      "marker");
  Renderer renderer(model, Config());
  const int camera = model.RequireId(mjOBJ_CAMERA, "cam");
  const int marker = model.RequireId(mjOBJ_GEOM, "marker");
  const Eigen::Vector3d points_C[] = {{0.5, 0.3, 2.5}, {-0.4, -0.2, 2.0}, {0.1, -0.35, 1.5}};
  for (const Eigen::Vector3d& p_C : points_C) {
    const Eigen::Isometry3d X_WC = OpticalCameraPose(model, camera);
    const Eigen::Vector3d p_W = X_WC * p_C;
    for (int k = 0; k < 3; ++k) model.model()->geom_pos[3 * marker + k] = p_W[k];
    mj_forward(model.model(), model.data());
    const RgbdFrame frame = renderer.Render();
    const Eigen::Vector2d expected = frame.intrinsics.Project(p_C);

    const Centroid in_depth = CentroidOf(frame.depth > 0.0f);
    std::vector<cv::Mat> bgr;
    cv::split(frame.color, bgr);
    const Centroid in_red = CentroidOf(bgr[2] > 128);
    ASSERT_GT(in_depth.pixels, 50) << p_C.transpose();
    // Issue: within 0.5 px. The ball's image is a disc of radius f r / z >= 7 px whose
    // centroid sits within 0.01 px of the projected centre (perspective bias ~ (r/z)^2 * offset),
    // so a flipped row or a half-pixel offset of the principal point fails.
    EXPECT_LT((in_depth.uv - expected).norm(), 0.5) << p_C.transpose();
    EXPECT_LT((in_red.uv - expected).norm(), 0.5) << "colour, " << p_C.transpose();
    EXPECT_EQ(in_red.pixels, in_depth.pixels);  // registered: same pixels in both images
    EXPECT_EQ(bgr[0].at<unsigned char>(int(expected.y() + 0.5), int(expected.x() + 0.5)), 0);
    // Depth at the disc centre is the ball's front: z - r (to the quantisation of 24 bits).
    EXPECT_NEAR(frame.depth.at<float>(int(expected.y() + 0.5), int(expected.x() + 0.5)),
                p_C.z() - 0.03, 0.003);
  }
}

TEST(RendererTest, MeanIntensityFallsWithTheLightScale) {
  MujocoModel model = MujocoModel::FromXmlText(
      SceneXml("<geom type='box' pos='2.1 0 0' size='0.1 5 5' material='checker'/>"
               "<geom type='box' pos='1.5 0.3 -0.3' size='0.2 0.2 0.2' rgba='0.2 0.6 0.3 1'/>",
               "<light name='lamp' pos='0.5 0 1' dir='1 0 -0.5' diffuse='1 1 1' ambient='0.1 0.1 0.1'/>")
          .insert(8,
                  "<asset><texture name='t' type='2d' builtin='checker' width='64' height='64' "
                  "rgb1='1 1 1' rgb2='0.3 0.3 0.3'/><material name='checker' texture='t' "
                  "texrepeat='4 4'/></asset>"),
      "lit_wall");
  LightingControl lighting(model.model());
  Renderer renderer(model, Config());
  double previous = 256.0;
  for (const double scale : {1.0, 0.3, 0.1, 0.0}) {
    LightingConfig config;
    config.light_scale = scale;
    config.ambient = 0.05;
    config.headlight = 0.2;
    lighting.Apply(config);
    const double mean = MeanIntensity(renderer.Render().color);
    EXPECT_LT(mean, previous) << "light scale " << scale;
    previous = mean;
  }
  EXPECT_EQ(previous, 0.0);  // scale 0: every light, headlight and ambient off -> black

  // Per-light override by name, and errors naming the light.
  LightingConfig dimmed;
  dimmed.lights = {{"lamp", 0.0}};
  lighting.Apply(dimmed);
  EXPECT_EQ(MeanIntensity(renderer.Render().color), 0.0);
  dimmed.lights = {{"lampp", 0.5}};
  try {
    lighting.Apply(dimmed);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "lights[0].name");
    EXPECT_NE(std::string(e.what()).find("no light 'lampp' in the model (lights: lamp)"),
              std::string::npos);
  }
  LightingConfig onboard;
  onboard.onboard_light.enabled = true;
  EXPECT_THROW(lighting.Apply(onboard), ConfigError);  // this scene has no onboard_spot
}

TEST(RendererTest, OnboardSpotLightsTheDarkWithTheVehicle) {
  const std::string world = ::testing::TempDir() + "black_wall.xml";
  std::ofstream(world) << "<mujoco><visual><headlight active='0'/></visual><worldbody>"
                          "<geom type='box' pos='3 0 1' size='0.1 5 5'/></worldbody></mujoco>";
  Plant plant = Plant::Load({world, "models/hexarotor.xml"}, 1'000'000);
  plant.Reset({0, 0, 1}, Eigen::Quaterniond::Identity());
  LightingControl lighting(plant.mujoco().model());
  Renderer renderer(plant.mujoco(), RenderConfig());
  LightingConfig config;
  lighting.Apply(config);
  EXPECT_EQ(MeanIntensity(renderer.Render().color), 0.0);  // no light in the world: black
  config.onboard_light.enabled = true;
  lighting.Apply(config);
  EXPECT_GT(MeanIntensity(renderer.Render().color), 10.0);  // the spot lights the wall ahead
}

}  // namespace
}  // namespace dve
