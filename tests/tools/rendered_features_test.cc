// The front end on rendered frames: a box standing on a floor in total darkness (a tiny inline
// model) and consecutive frames of the dark room at light scale 0.05, scored against the true
// geometry (rendered depth and true camera poses).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core/utility.hpp>

#include "estimator/features/feature_extractor.h"
#include "sim/physics/plant.h"
#include "sim/render/lighting.h"
#include "sim/render/renderer.h"
#include "tools/feature_eval/feature_eval.h"
#include "tools/feature_eval/rendered_world.h"

namespace dve {
namespace {

// Floor, back wall 5 m away and a 0.6 m box; no light at all (no headlight, no lights). The
// camera looks along +y from below the box top, pitched 7 deg down, so the box's silhouette
// runs along the image axes.
constexpr const char* kBoxOnFloor = R"(
<mujoco model="box_on_floor">
  <visual>
    <headlight active="0" ambient="0 0 0" diffuse="0 0 0" specular="0 0 0"/>
  </visual>
  <worldbody>
    <geom name="floor" type="plane" size="6 6 0.1"/>
    <geom name="wall" type="plane" pos="0 5 1" xyaxes="1 0 0 0 0 1" size="6 6 0.1"/>
    <geom name="box" type="box" pos="0 2.3 0.3" size="0.3 0.3 0.3"/>
    <camera name="d435" pos="0.05 0.4 0.45" xyaxes="1 0 0 0 0.1219 0.9925"/>
  </worldbody>
</mujoco>)";

TEST(RenderedFeaturesTest, BoxOnFloorInDarknessGivesDepthKeypointsOnlyAtCorners) {
  cv::setNumThreads(1);
  MujocoModel model = MujocoModel::FromXmlText(kBoxOnFloor, "box_on_floor");
  Renderer renderer(model, RenderConfig{});
  LightingConfig darkness;
  darkness.light_scale = 0.0;
  LightingControl(model.model()).Apply(darkness);
  mj_forward(model.model(), model.data());
  const RgbdFrame frame = renderer.Render();
  const Eigen::Isometry3d X_WC = OpticalCameraPose(model, model.RequireId(mjOBJ_CAMERA, "d435"));
  ASSERT_EQ(cv::countNonZero(frame.color.reshape(1)), 0);  // total darkness

  FeatureExtractor extractor(FeaturesConfig{});
  FrontEndReport report;
  const FeatureList features = extractor.Extract(frame, &report);
  std::vector<Eigen::Vector2d> corners_px;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p_W(i & 1 ? 0.3 : -0.3, i & 2 ? 2.6 : 2.0, i & 4 ? 0.6 : 0.0);
    corners_px.push_back(frame.intrinsics.Project(X_WC.inverse() * p_W));
  }
  ASSERT_GE(features.size(), 2u);
  // 2 px: the corner pixel is within one pixel of the projected vertex along each axis.
  for (const Feature& f : features) {
    EXPECT_EQ(f.modality, FeatureModality::kDepth);
    double nearest = 1e9;
    for (const Eigen::Vector2d& c : corners_px) nearest = std::min(nearest, (c - f.uv_px).norm());
    EXPECT_LE(nearest, 2.0) << "keypoint off the corners at " << f.uv_px.transpose();
  }
  // Both silhouette corners (top of the front face: indices 4 and 5) are found.
  for (int i : {4, 5}) {
    double nearest = 1e9;
    for (const Feature& f : features) nearest = std::min(nearest, (corners_px[i] - f.uv_px).norm());
    EXPECT_LE(nearest, 2.0) << "corner " << corners_px[i].transpose() << " missed";
  }
}

// Consecutive frames 0.1 s apart (0.5 m/s forward, 20 deg/s yaw) along a short path in the dark
// room at light 0.05, scored against the true correspondences over five frame pairs.
TEST(RenderedFeaturesTest, DarkRoomConsecutiveFramesMatchWithHighPrecision) {
  cv::setNumThreads(1);
  RenderedWorld world(Scenario{});
  LightingConfig dim;
  dim.light_scale = 0.05;
  FeatureExtractor extractor(FeaturesConfig{});
  std::vector<RenderedView> views;
  std::vector<FeatureList> features;
  for (int k = 0; k < 6; ++k) {
    const double yaw_rad = (-10.0 + 2.0 * k) * M_PI / 180.0;
    views.push_back(world.Render(WorldConfig{}.start_p_WB + Eigen::Vector3d(0.05 * k, 0.0, 0.0),
                                 yaw_rad, dim));
    features.push_back(extractor.Extract(views.back().frame));
  }
  ScoreTotals totals;
  for (int k = 0; k + 1 < 6; ++k) {
    totals.Add(ScorePair({&views[k].frame, views[k].X_WC}, {&views[k + 1].frame, views[k + 1].X_WC},
                         features[k], features[k + 1], DescriptorMatchConfig{}, 3.0));
  }
  // Enough matches for one wrong match to move the precision by at most 1/30.
  ASSERT_GE(totals.sum.matches, 30) << totals.sum.features_a << " features";
  // The issue's claim: precision >= 0.9 against the true correspondences (3 px: keypoints sit
  // on whole pixels in both frames, so a true match can be off by up to ~1.5 px plus the
  // detector's own jitter).
  EXPECT_GE(totals.Precision(), 0.9) << totals.sum.correct << " of " << totals.sum.matches;
}

}  // namespace
}  // namespace dve
