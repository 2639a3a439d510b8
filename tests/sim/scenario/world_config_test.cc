// Validation messages of the world and render sections, one case each, and path resolution.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sim/scenario/scenario_yaml.h"
#include "tests/test_utilities/scenario_errors.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

using testing::ScenarioLoadError;

TEST(WorldConfigTest, RelativePathsResolveAgainstTheRepositoryRoot) {
  EXPECT_TRUE(std::filesystem::exists(RepositoryRoot() + "/models/dark_room.xml"));
  EXPECT_EQ(ResolveRepositoryPath("models/hexarotor.xml"), RepositoryRoot() + "/models/hexarotor.xml");
  EXPECT_EQ(ResolveRepositoryPath("/abs/x.xml"), "/abs/x.xml");
  const Scenario s = LoadScenarioYaml(
      "world:\n  model: models/flight_arena.xml\n  lighting:\n    light_scale: 0.2\n"
      "    lights:\n      - {name: arena_dark_east, scale: 0}\n",
      "ok.yaml");
  EXPECT_EQ(s.world.model, "models/flight_arena.xml");
  ASSERT_EQ(s.world.lighting.lights.size(), 1u);
  EXPECT_EQ(s.world.lighting.lights[0].scale, 0.0);
  EXPECT_FALSE(s.world.lighting.onboard_light.enabled);  // off by default
}

TEST(WorldConfigTest, PropsAreComposedBetweenTheWorldAndTheVehicle) {
  const Scenario s = LoadScenarioYaml(
      "world:\n  model: models/flight_arena.xml\n  props: [models/arena_low_crates.xml]\n",
      "ok.yaml");
  const std::vector<std::string> files = WorldModelFiles(s.world);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0], RepositoryRoot() + "/models/flight_arena.xml");
  EXPECT_EQ(files[1], RepositoryRoot() + "/models/arena_low_crates.xml");
  EXPECT_EQ(files[2], RepositoryRoot() + "/models/hexarotor.xml");
  EXPECT_EQ(WorldModelFiles(WorldConfig{}).size(), 2u);  // no props by default
}

struct ValidationCase {
  const char* yaml;
  const char* expected;
};

class WorldRenderValidationTest : public ::testing::TestWithParam<ValidationCase> {};

TEST_P(WorldRenderValidationTest, MessageNamesLineKeyAndValue) {
  EXPECT_THAT(ScenarioLoadError(GetParam().yaml), HasSubstr(GetParam().expected));
}

INSTANTIATE_TEST_SUITE_P(
    EveryMessage, WorldRenderValidationTest,
    ::testing::Values(
        ValidationCase{"world:\n  model: \"\"\n", "bad.yaml:2: world.model: must name an MJCF file"},
        ValidationCase{"world:\n  model: models/nope.xml\n",
                       "bad.yaml:2: world.model: file 'models/nope.xml' not found (resolved to '"},
        ValidationCase{"world:\n  vehicle: /no/such/vehicle.xml\n",
                       "bad.yaml:2: world.vehicle: file '/no/such/vehicle.xml' not found"},
        ValidationCase{"world:\n  props: [models/arena_low_crates.xml, models/no_crates.xml]\n",
                       "world.props[1]: file 'models/no_crates.xml' not found"},
        ValidationCase{"world:\n  start_p_WB: [0, .nan, 1]\n",
                       "bad.yaml:2: world.start_p_WB: must be finite, got nan"},
        ValidationCase{"world:\n  start_yaw_deg: 400\n",
                       "bad.yaml:2: world.start_yaw_deg: must be in [-360, 360], got 400"},
        ValidationCase{"world:\n  lighting:\n    light_scale: -1\n",
                       "bad.yaml:3: world.lighting.light_scale: must be in [0, 100], got -1"},
        ValidationCase{"world:\n  lighting:\n    headlight: 2\n",
                       "bad.yaml:3: world.lighting.headlight: must be in [0, 1], got 2"},
        ValidationCase{"world:\n  lighting:\n    ambient: -0.1\n",
                       "bad.yaml:3: world.lighting.ambient: must be in [0, 1], got -0.1"},
        // An absent key has no line of its own; the loader names the nearest enclosing key's.
        ValidationCase{"world:\n  lighting:\n    lights:\n      - {scale: 0.5}\n",
                       "world.lighting.lights[0].name: must name a light of the model"},
        ValidationCase{"world:\n  lighting:\n    lights:\n      - {name: a, scale: -2}\n",
                       "bad.yaml:4: world.lighting.lights[0].scale: must be in [0, 100], got -2"},
        ValidationCase{"world:\n  lighting:\n    lights:\n      - {name: a}\n      - {name: a}\n",
                       "bad.yaml:5: world.lighting.lights[1].name: light 'a' is listed twice"},
        ValidationCase{"world:\n  lighting:\n    onboard_light:\n      intensity: -1\n",
                       "bad.yaml:4: world.lighting.onboard_light.intensity: must be in [0, 100], "
                       "got -1"},
        ValidationCase{"world:\n  lighting:\n    onboard_light:\n      cutoff_deg: 120\n",
                       "bad.yaml:4: world.lighting.onboard_light.cutoff_deg: must be in [1, 90], "
                       "got 120"},
        ValidationCase{"world:\n  lighting:\n    onboard_light:\n      exponent: 200\n",
                       "bad.yaml:4: world.lighting.onboard_light.exponent: must be in [0, 128], "
                       "got 200"},
        ValidationCase{"world:\n  generator:\n    lights: {min: 2, max: 9}\n",
                       "bad.yaml:3: world.generator.lights.max: must be in [1, 6], got 9"},
        ValidationCase{"world:\n  generator:\n    length_m:\n      min: 8\n      max: 7\n",
                       "bad.yaml:5: world.generator.length_m.max: must be >= min (8), got 7"},
        ValidationCase{"world:\n  generator:\n    texture_contrast: {min: -0.1, max: 0.5}\n",
                       "bad.yaml:3: world.generator.texture_contrast.min: must be in [0, 1], "
                       "got -0.1"},
        ValidationCase{"world:\n  generator:\n    path_clearance_m: 9\n",
                       "bad.yaml:3: world.generator.path_clearance_m: must be in [0, 5], got 9"},
        ValidationCase{"world:\n  generator:\n    enable: true\n",
                       "bad.yaml:3: world.generator.enable: unknown key"},
        ValidationCase{"render:\n  camera: \"\"\n", "bad.yaml:2: render.camera: must name an MJCF camera"},
        ValidationCase{"render:\n  width_px: 8\n", "bad.yaml:2: render.width_px: must be in [16, 4096], got 8"},
        ValidationCase{"render:\n  height_px: 5000\n",
                       "bad.yaml:2: render.height_px: must be in [16, 4096], got 5000"},
        ValidationCase{"render:\n  fov_y_deg: 180\n",
                       "bad.yaml:2: render.fov_y_deg: must be in [1, 170], got 180"},
        ValidationCase{"render:\n  camera_pitch_deg: -95\n",
                       "bad.yaml:2: render.camera_pitch_deg: must be in [-90, 90], got -95"},
        ValidationCase{"render:\n  near_m: 0\n", "bad.yaml:2: render.near_m: must be in [0.0001, 10], got 0"},
        ValidationCase{"render:\n  near_m: 1\n  far_m: 0.5\n",
                       "bad.yaml:3: render.far_m: must be > near_m (1), got 0.5"},
        ValidationCase{"render:\n  far_m: 1e5\n",
                       "bad.yaml:2: render.far_m: must be in [0.05, 10000], got 100000"}));

}  // namespace
}  // namespace dve
