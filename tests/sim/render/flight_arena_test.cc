// The flight arena: room for the paper's 4.8 x 1.95 m rectangle, a lit and a very dark half.
#include <gtest/gtest.h>

#include <string>

#include "sim/physics/mujoco_model.h"
#include "sim/scenario/world_config.h"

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
  // Margin: no obstacle within 0.75 m of the path (no wall within 1 m), beyond the vehicle's own
  // 0.43 m reach (arm 0.29 m + propeller radius 0.14 m). The east storage zone stands as near
  // as that so the forward camera has depth structure within the D435's range.
  constexpr double kClearance = 0.75 + 0.43;
  constexpr double kWallClearance = 1.0 + 0.43;
  EXPECT_GE(6.0 - 2.4, kWallClearance);    // east and west walls at x = +-6
  EXPECT_GE(4.0 - 0.975, kWallClearance);  // north and south walls at y = +-4
  const int vehicle = mj_name2id(m, mjOBJ_BODY, "vehicle");
  ASSERT_GE(vehicle, 0);
  int checked = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE) continue;  // floor, walls, ceiling: checked above
    if (m->body_rootid[m->geom_bodyid[g]] == vehicle) continue;  // the vehicle itself
    const mjtNum* size = m->geom_size + 3 * g;
    const mjtNum* p = d->geom_xpos + 3 * g;
    const mjtNum* R = d->geom_xmat + 9 * g;  // row-major, geom axes in the columns
    double distance = DistanceToRectangle(p[0], p[1]) - size[0];  // cylinders and spheres
    if (m->geom_type[g] == mjGEOM_BOX) {
      // The footprint's outline, sampled every ~1 cm (boxes here stand upright).
      distance = 1e9;
      for (int k = 0; k < 400; ++k) {
        const double t = -1.0 + 2.0 * (k % 100) / 99.0;
        const double a = k < 200 ? t : (k < 300 ? -1.0 : 1.0);
        const double b = k < 100 ? -1.0 : (k < 200 ? 1.0 : t);
        const double x = p[0] + R[0] * a * size[0] + R[1] * b * size[1];
        const double y = p[1] + R[3] * a * size[0] + R[4] * b * size[1];
        distance = std::min(distance, DistanceToRectangle(x, y));
      }
    }
    EXPECT_GT(distance, kClearance) << mj_id2name(m, mjOBJ_GEOM, g);
    ++checked;
  }
  EXPECT_GE(checked, 20);  // the arena's crates, pillars, boxes and the shelf's parts
}

TEST(FlightArenaTest, LowCratePropsStandOnTheFloorWellBelowTheFlightAltitude) {
  const MujocoModel arena = MujocoModel::Compose(
      {ResolveRepositoryPath("models/flight_arena.xml"),
       ResolveRepositoryPath("models/arena_low_crates.xml"),
       ResolveRepositoryPath("models/hexarotor.xml")});
  const mjModel* m = arena.model();
  const mjData* d = arena.data();
  int crates = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name == nullptr || std::string(name).rfind("low_crate_", 0) != 0) continue;
    ASSERT_EQ(m->geom_type[g], mjGEOM_BOX) << name;
    const double z = d->geom_xpos[3 * g + 2], half_height = m->geom_size[3 * g + 2];
    EXPECT_NEAR(z - half_height, 0.0, 1e-9) << name;       // on the floor
    EXPECT_LE(z + half_height, 1.2 - 0.6) << name;         // 0.6 m below the rectangle's 1.2 m
    // Inside the rectangle's footprint, where the forward camera sees them from the west half.
    EXPECT_LT(std::fabs(d->geom_xpos[3 * g]), 2.4) << name;
    EXPECT_LT(std::fabs(d->geom_xpos[3 * g + 1]), 0.975) << name;
    ++crates;
  }
  EXPECT_EQ(crates, 4);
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
