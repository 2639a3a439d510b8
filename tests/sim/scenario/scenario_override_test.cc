// Overrides (`dve run --set`, a study's `set` and sweep) go through the strict loader like the
// file's own keys, and a bad one is named as an override.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/scenario_yaml.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

constexpr const char* kScenario = "scenarios/rectangle_flight_truth.yaml";

std::string ErrorOf(const std::vector<ScenarioOverride>& overrides) {
  try {
    LoadScenarioFile(kScenario, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioOverrideTest, ReplacesAKeyTheFileGives) {
  const Scenario s = LoadScenarioFile(kScenario, {{"reference.rectangle.speed_m_s", "0.25"}});
  EXPECT_EQ(s.reference.rectangle.speed_m_s, 0.25);
  EXPECT_EQ(s.reference.rectangle.length_m, 4.8);  // its neighbours stay as the file has them
}

TEST(ScenarioOverrideTest, AddsAKeyAndSectionTheFileLeavesOut) {
  const Scenario s = LoadScenarioFile(
      kScenario, {{"world.lighting.light_scale", "0.3"}, {"render.width_px", "320"}});
  EXPECT_EQ(s.world.lighting.light_scale, 0.3);
  EXPECT_EQ(s.render.width_px, 320);
}

TEST(ScenarioOverrideTest, TakesListsAndParsesAssignments) {
  const ScenarioOverride o = ParseScenarioOverride("world.start_p_WB=[1, 2, 0.5]");
  EXPECT_EQ(o.key_path, "world.start_p_WB");
  const Scenario s = LoadScenarioFile(kScenario, {o});
  EXPECT_EQ(s.world.start_p_WB, Eigen::Vector3d(1, 2, 0.5));
  EXPECT_THROW(ParseScenarioOverride("no_equals_sign"), ScenarioError);
  EXPECT_THROW(ParseScenarioOverride("=1"), ScenarioError);
}

TEST(ScenarioOverrideTest, AMisspeltKeyIsNamedWithItsNearestKey) {
  EXPECT_THAT(ErrorOf({{"world.lighting.ligth_scale", "0.3"}}),
              HasSubstr("override world.lighting.ligth_scale=0.3: unknown key 'ligth_scale' in "
                        "'world.lighting' (did you mean 'light_scale'?)"));
  EXPECT_THAT(ErrorOf({{"duration_s.x", "1"}}), HasSubstr("'duration_s' has no keys below it"));
}

TEST(ScenarioOverrideTest, AnOutOfRangeValueIsNamedAsTheOverride) {
  EXPECT_THAT(ErrorOf({{"reference.rectangle.speed_m_s", "-1"}}),
              HasSubstr("override reference.rectangle.speed_m_s=-1: "
                        "reference.rectangle.speed_m_s: must be in [0.01, 10], got -1"));
}

TEST(ScenarioOverrideTest, AWrongTypeOrMalformedValueIsAnError) {
  EXPECT_THAT(ErrorOf({{"reference.rectangle.speed_m_s", "fast"}}),
              HasSubstr("reference.rectangle.speed_m_s: expected a number"));
  EXPECT_THAT(ErrorOf({{"reference.rectangle.speed_m_s", "[1,"}}),
              HasSubstr("malformed YAML value"));
}

}  // namespace
}  // namespace dve
