// The dark room model seen through the onboard camera: real texture where there are posters
// and furniture, none on the plain walls, and light that the scenario controls region by region.
#include <gtest/gtest.h>

#include "tests/sim/render/world_view.h"

namespace dve::testing {
namespace {

const Eigen::Vector3d kStart(0.0, 0.0, 1.2);  // WorldConfig's default start, looking east

class DarkRoomTest : public ::testing::Test {
 protected:
  WorldView room_{"models/dark_room.xml"};
};

TEST_F(DarkRoomTest, LitViewHasTextureAndPlainWallHasNone) {
  // Issue: at least 300 ORB keypoints in a lit frame of the dark room.
  EXPECT_GE(OrbKeypoints(room_.View(kStart, 0.0, LightScale(1.0)).color), 300);
  // 1.5 m from the plain south wall, which fills the whole view.
  const RgbdFrame wall = room_.View({0.0, -1.0, 1.2}, -90.0, LightScale(1.0));
  EXPECT_GT(MeanIntensity(wall.color), 20.0);  // lit: the lack of corners is not darkness
  // "Almost none": ORB on a smooth shading gradient; 10 allows a stray response at a seam.
  EXPECT_LE(OrbKeypoints(wall.color), 10);
  EXPECT_EQ(cv::countNonZero(wall.depth > 0.0f), 640 * 480);  // depth sees the wall everywhere
}

TEST_F(DarkRoomTest, DimmingDarkensColourButNotDepth) {
  const RgbdFrame lit = room_.View(kStart, 0.0, LightScale(1.0));
  const RgbdFrame dim = room_.View(kStart, 0.0, LightScale(0.05));
  const double lit_mean = MeanIntensity(lit.color);
  const double dim_mean = MeanIntensity(dim.color);
  EXPECT_GT(lit_mean, 40.0);
  // Colour is linear in the light below saturation: 0.05 of the light gives ~0.05 of the
  // intensity, plus 8-bit rounding; 0.1 leaves room for that rounding.
  EXPECT_LT(dim_mean, 0.1 * lit_mean);
  // Depth does not depend on light: the furniture is all still there.
  EXPECT_EQ(cv::norm(lit.depth, dim.depth, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::countNonZero(lit.depth > 0.0f), 640 * 480);  // a closed room: every pixel hits
}

TEST_F(DarkRoomTest, RegionsDimByLightName) {
  const double all_lit = MeanIntensity(room_.View(kStart, 0.0, LightScale(1.0)).color);
  LightingConfig east_dark;
  east_dark.lights = {{"light_ne", 0.02}, {"light_se", 0.02}};
  const double east_view = MeanIntensity(room_.View(kStart, 0.0, east_dark).color);
  const double west_view = MeanIntensity(room_.View(kStart, 180.0, east_dark).color);
  // Looking east into the dimmed half: much darker than with all lights; looking west into the
  // lit half: brighter than looking east (the west lights still reach it at full power).
  EXPECT_LT(east_view, 0.5 * all_lit);
  EXPECT_GT(west_view, 2.0 * east_view);
}

}  // namespace
}  // namespace dve::testing
