#include "sim/world/room_generator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/physics/mujoco_model.h"
#include "sim/physics/plant.h"
#include "tests/sim/render/world_view.h"

namespace dve {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using RowMajor3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Scenario HandheldScenario() {
  Scenario s;
  s.world.generator.enabled = true;
  s.reference.kind = "handheld";
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(-1.5, -1.0, 1.3), Eigen::Vector3d(1.5, -0.5, 1.4),
        Eigen::Vector3d(1.0, 1.2, 1.3), Eigen::Vector3d(-1.2, 0.8, 1.2)}) {
    HandheldWaypointConfig w;
    w.position = p;
    s.reference.handheld.waypoints.push_back(w);
  }
  return s;
}

Scenario RectangleFlightScenario() {
  Scenario s;
  s.world.generator.enabled = true;
  s.reference.kind = "rectangle";
  s.reference.rectangle.start = {-2.4, -1.0, 1.0};
  s.world.start_p_WB = {-2.4, -1.0, 0.1};
  return s;
}

std::string Generate(const Scenario& s) {
  return GenerateRoom(s.world.generator, ReferencePathSamples(s)).mjcf;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RoomGenerator, SameSeedGivesTheSameBytesAndAnotherSeedAnotherRoom) {
  Scenario s = HandheldScenario();
  const std::string first = Generate(s);
  EXPECT_EQ(Generate(s), first);
  s.world.generator.seed = 2;
  EXPECT_NE(Generate(s), first);
}

TEST(RoomGenerator, DrawsWithinTheRanges) {
  Scenario s = HandheldScenario();
  RoomGeneratorConfig& g = s.world.generator;
  g.length_m = {7.0, 7.5};
  g.width_m = {5.0, 5.5};
  g.height_m = {2.5, 2.6};
  g.lights = {3, 3};
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    g.seed = seed;
    const GeneratedRoom room = GenerateRoom(g, ReferencePathSamples(s));
    EXPECT_GE(room.size_m.x(), 7.0);
    EXPECT_LE(room.size_m.x(), 7.5);
    EXPECT_GE(room.size_m.y(), 5.0);
    EXPECT_LE(room.size_m.y(), 5.5);
    EXPECT_GE(room.size_m.z(), 2.5);
    EXPECT_LE(room.size_m.z(), 2.6);
    EXPECT_EQ(room.lights, 3);
    EXPECT_LE(room.furniture.size(), 12u);
    const MujocoModel model = MujocoModel::FromXmlText(room.mjcf, "generated room");
    EXPECT_EQ(model.model()->nlight, 3);
    EXPECT_GE(model.RequireId(mjOBJ_LIGHT, "light_3"), 0);
  }
}

// Horizontal distance from q to the box geom g of the loaded model (0 inside) [m].
double DistanceToGeom(const mjModel* m, const mjData* d, int g, const Eigen::Vector2d& q_W) {
  const Eigen::Map<const RowMajor3d> R_WG(d->geom_xmat + 9 * g);
  const Eigen::Map<const Eigen::Vector3d> p_WG(d->geom_xpos + 3 * g);
  const Eigen::Map<const Eigen::Vector3d> half(m->geom_size + 3 * g);
  // Furniture turns about z only, so the box's footprint is its x-y rectangle.
  EXPECT_NEAR(R_WG(2, 2), 1.0, 1e-9);
  const Eigen::Vector2d q_G = R_WG.topLeftCorner<2, 2>().transpose() * (q_W - p_WG.head<2>());
  return (q_G.cwiseAbs() - half.head<2>()).cwiseMax(0.0).norm();
}

// Checks the MJCF itself, as MuJoCo loads it: every furniture geom lies inside the walls and
// keeps the clearance from every path sample; over several seeds and both kinds of path.
TEST(RoomGenerator, FurnitureNeverMeetsTheWallsOrThePath) {
  for (const Scenario& base : {HandheldScenario(), RectangleFlightScenario()}) {
    const std::vector<Eigen::Vector3d> path = ReferencePathSamples(base);
    ASSERT_GT(path.size(), 100u);
    std::size_t pieces = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      RoomGeneratorConfig g = base.world.generator;
      g.seed = seed;
      const GeneratedRoom room = GenerateRoom(g, path);
      pieces += room.furniture.size();
      MujocoModel model = MujocoModel::FromXmlText(room.mjcf, "generated room");
      const mjModel* m = model.model();
      const mjData* d = model.data();
      const double east = d->geom_xpos[3 * model.RequireId(mjOBJ_GEOM, "wall_east")];
      const double west = d->geom_xpos[3 * model.RequireId(mjOBJ_GEOM, "wall_west")];
      const double north = d->geom_xpos[3 * model.RequireId(mjOBJ_GEOM, "wall_north") + 1];
      const double south = d->geom_xpos[3 * model.RequireId(mjOBJ_GEOM, "wall_south") + 1];
      const double ceiling = d->geom_xpos[3 * model.RequireId(mjOBJ_GEOM, "ceiling") + 2];
      int furniture_geoms = 0;
      for (int geom = 0; geom < m->ngeom; ++geom) {
        const std::string body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[geom]);
        if (body.rfind("furniture_", 0) != 0) continue;
        ++furniture_geoms;
        ASSERT_EQ(m->geom_type[geom], mjGEOM_BOX);
        const Eigen::Map<const RowMajor3d> R(d->geom_xmat + 9 * geom);
        const Eigen::Map<const Eigen::Vector3d> p(d->geom_xpos + 3 * geom);
        const Eigen::Map<const Eigen::Vector3d> half(m->geom_size + 3 * geom);
        for (int corner = 0; corner < 8; ++corner) {
          const Eigen::Vector3d sign(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
          const Eigen::Vector3d c = p + R * sign.cwiseProduct(half);
          EXPECT_LT(c.x(), east) << body;
          EXPECT_GT(c.x(), west) << body;
          EXPECT_LT(c.y(), north) << body;
          EXPECT_GT(c.y(), south) << body;
          EXPECT_GT(c.z(), -1e-9) << body;  // on the floor, not in it
          EXPECT_LT(c.z(), ceiling) << body;
        }
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector3d& q : path) {
          nearest = std::min(nearest, DistanceToGeom(m, d, geom, q.head<2>()));
        }
        // 1 mm, ten times what rounding the MJCF's positions (m) and angles (deg) to 4
        // decimals can move a corner within 1 m of its centre: 1e-4 m + 1 m * 1e-4 * pi/180.
        EXPECT_GE(nearest, g.path_clearance_m - 1e-3) << body << " seed " << seed;
      }
      EXPECT_GE(furniture_geoms, static_cast<int>(room.furniture.size()));
      // The path samples themselves lie in the room, clear of the walls.
      for (const Eigen::Vector3d& q : path) {
        EXPECT_GE(east - q.x(), g.path_clearance_m - 1e-3);
        EXPECT_GE(q.x() - west, g.path_clearance_m - 1e-3);
        EXPECT_GE(north - q.y(), g.path_clearance_m - 1e-3);
        EXPECT_GE(q.y() - south, g.path_clearance_m - 1e-3);
      }
    }
    // Clear of the path is not the same as empty: the default ranges place furniture.
    EXPECT_GE(pieces, 8u * 4u) << base.reference.kind;
  }
}

TEST(RoomGenerator, APathTooLongForTheRoomNamesTheKey) {
  Scenario s = RectangleFlightScenario();
  s.world.generator.length_m = {5.0, 8.0};
  try {
    Generate(s);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "world.generator.length_m.min");
    EXPECT_THAT(e.problem(), HasSubstr("the path spans 4.8 m along x; with path_clearance_m 0.7 "
                                       "the room needs at least 6.2 m, got 5"));
  }
  s = RectangleFlightScenario();
  s.world.generator.height_m = {2.0, 3.0};
  s.reference.rectangle.start.z() = 1.9;
  EXPECT_THROW(Generate(s), ConfigError);
}

TEST(RoomGenerator, AnEnabledGeneratorHasNoModelFilesUntilItsRoomIsWritten) {
  const Scenario s = HandheldScenario();
  EXPECT_THROW(WorldModelFiles(s.world), ConfigError);
  const fs::path dir = fs::temp_directory_path() / "dve_room_generator_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Scenario generated = WithGeneratedRoom(s, dir.string());
  EXPECT_FALSE(generated.world.generator.enabled);
  EXPECT_EQ(generated.world.model, (dir / kGeneratedRoomFile).string());
  EXPECT_EQ(ReadFile(dir / kGeneratedRoomFile), Generate(s));
  const Plant plant = Plant::Load(WorldModelFiles(generated.world), 1'000'000);
  EXPECT_GE(plant.mujoco().RequireId(mjOBJ_GEOM, "wall_north"), 0);
  fs::remove_all(dir);
}

TEST(RoomGenerator, TheRecordedScenarioKeepsTheGenerator) {
  const Scenario original = HandheldScenario();
  Scenario ran = original;
  ran.world.model = "/somewhere/room.xml";
  ran.world.generator.enabled = false;
  ran.duration_s = 3.0;
  const Scenario recorded = AsRecorded(ran, original);
  EXPECT_TRUE(recorded.world.generator.enabled);
  EXPECT_EQ(recorded.world.model, original.world.model);
  EXPECT_EQ(recorded.duration_s, 3.0);  // the rest as it ran
  EXPECT_EQ(AsRecorded(RectangleFlightScenario(), Scenario()).reference.kind, "rectangle");
}

// The room renders with the vehicle in it: a lit room seen from the path's start shows walls
// and furniture (depth within the room) and visual texture.
TEST(RoomGenerator, TheGeneratedRoomRenders) {
  Scenario s = HandheldScenario();
  s.world.generator.texture_contrast = {0.5, 0.6};
  const fs::path dir = fs::temp_directory_path() / "dve_room_generator_render_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Scenario generated = WithGeneratedRoom(s, dir.string());
  testing::WorldView view(generated.world.model);
  const Eigen::Vector3d start = ReferencePathSamples(s).front();
  const RgbdFrame frame = view.View(start, 0.0, testing::LightScale(1.0));
  // Lit by its ceiling lights, the room is neither black nor washed out (grey levels of 255).
  const double grey = testing::MeanIntensity(frame.color);
  EXPECT_GT(grey, 10.0);
  EXPECT_LT(grey, 245.0);
  // Every pixel sees a surface of the closed room: depth is finite and no farther than its
  // diagonal (9 x 7 x 3.2 m at most: 11.8 m).
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(frame.depth, &lo, &hi);
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(hi, 11.8);
  EXPECT_GT(testing::OrbKeypoints(frame.color), 20);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dve
