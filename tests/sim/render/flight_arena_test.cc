// The flight arena: room for the paper's 4.8 x 1.95 m rectangle, a lit and a very dark half.
#include <gtest/gtest.h>

#include "tests/sim/render/world_view.h"

namespace dve::testing {
namespace {

// Horizontal distance [m] from (x, y) to the edges of the rectangle |x| <= 2.4, |y| <= 0.975.
double DistanceToRectangle(double x, double y) {
  const double dx = std::fabs(x) - 2.4, dy = std::fabs(y) - 0.975;
  if (dx <= 0.0 && dy <= 0.0) return std::min(-dx, -dy);  // inside: to the nearest edge
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

TEST(FlightArenaTest, RectangleFitsWithMargin) {
  WorldView arena("models/flight_arena.xml");
  const mjModel* m = arena.plant().mujoco().model();
  const mjData* d = arena.plant().mujoco().data();
  // Margin: no obstacle and no wall within 1 m of the path, beyond the vehicle's own 0.43 m
  // reach (arm 0.29 m + propeller radius 0.14 m).
  constexpr double kClearance = 1.0 + 0.43;
  EXPECT_GE(6.0 - 2.4, kClearance);    // east and west walls at x = +-6
  EXPECT_GE(4.0 - 0.975, kClearance);  // north and south walls at y = +-4
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE) continue;  // floor, walls, ceiling: checked above
    const mjtNum* size = m->geom_size + 3 * g;
    const double reach = m->geom_type[g] == mjGEOM_CYLINDER ? size[0] : std::hypot(size[0], size[1]);
    const double distance = DistanceToRectangle(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]);
    if (m->geom_bodyid[g] != 0) continue;  // the vehicle itself
    EXPECT_GT(distance - reach, kClearance) << mj_id2name(m, mjOBJ_GEOM, g);
  }
}

TEST(FlightArenaTest, LitHalfIsTexturedAndDarkHalfIsNearlyBlack) {
  WorldView arena("models/flight_arena.xml");
  const RgbdFrame west = arena.View({-2.4, 0.0, 1.2}, 180.0, LightScale(1.0));
  const RgbdFrame east = arena.View({2.4, 0.0, 1.2}, 0.0, LightScale(1.0));
  EXPECT_GT(MeanIntensity(west.color), 60.0);
  EXPECT_GE(OrbKeypoints(west.color), 300);  // the posters of the lit west wall
  // Very dark: below 2 % of full scale (the one dim light is there for low-light sensors).
  EXPECT_LT(MeanIntensity(east.color), 5.0);
  // ... yet depth sees the pillar and the wall.
  EXPECT_EQ(cv::countNonZero(east.depth > 0.0f), 640 * 480);
}

}  // namespace
}  // namespace dve::testing
