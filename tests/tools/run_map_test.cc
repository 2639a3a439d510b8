// The maps of an estimator run through `dve run`: files, metrics, the map criterion and
// determinism, on the default scenario shortened to 4 s at 320 x 240 (take-off and the start
// of the first side; enough frames for both maps).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/scenario/scenario_yaml.h"
#include "tests/test_utilities/run_dve.h"

namespace dve {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunDve;
using testing::WriteTemporaryFile;

constexpr const char* kMapFiles[] = {"map_estimate.ply", "map_reference.ply", "map_estimate.bt",
                                     "map_reference.bt", "map_estimate.png"};

Scenario Short(double map_accuracy_p90_max_m) {
  Scenario s = LoadScenarioFile("scenarios/rectangle_flight_lowlight.yaml");
  s.name = "run_map_test";
  s.render.width_px = 320;
  s.render.height_px = 240;
  s.duration_s = 4.0;
  s.pass_criteria = PassCriteriaConfig{};
  s.pass_criteria.map_accuracy_p90_max_m = map_accuracy_p90_max_m;
  return s;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

TEST(RunMapTest, TwoRunsOfOneSeedWriteByteIdenticalMapsAndScoreThem) {
  const std::string scenario =
      WriteTemporaryFile("run_map.yaml", ScenarioToYaml(Short(/*any map passes:*/ 100.0)));
  std::string first[std::size(kMapFiles)];
  for (int copy = 0; copy < 2; ++copy) {
    const std::string out = ::testing::TempDir() + "run_map_" + std::to_string(copy);
    std::filesystem::remove_all(out);
    const auto result = RunDve("run " + scenario + " --out " + out);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_THAT(result.output, HasSubstr("PASS map_accuracy_p90_max_m"));
    EXPECT_THAT(result.output, HasSubstr("map time: fusing"));
    // liboctomap's serialiser prints " done." unless silenced; the terminal is the user's.
    EXPECT_THAT(result.output, Not(HasSubstr(" done.")));
    for (std::size_t f = 0; f < std::size(kMapFiles); ++f) {
      const std::string path = out + "/" + kMapFiles[f];
      ASSERT_TRUE(std::filesystem::exists(path)) << path;
      EXPECT_FALSE(std::filesystem::exists(path + ".partial")) << path;
      const std::string bytes = ReadBytes(path);
      if (copy == 0) first[f] = bytes;
      // The figure goes through cairo's PNG encoder; the maps must match byte for byte.
      if (copy == 1 && f < 4) {
        EXPECT_EQ(bytes, first[f]) << kMapFiles[f] << " differs";
      }
    }
    std::ifstream metrics_file(out + "/metrics.json");
    const nlohmann::json map = nlohmann::json::parse(metrics_file)["map"];
    EXPECT_EQ(map["voxel_m"].get<double>(), 0.05);
    EXPECT_GT(map["estimate_voxels"].get<int>(), 1000);
    EXPECT_GT(map["reference_voxels"].get<int>(), 1000);
    for (const char* direction : {"accuracy", "completeness"}) {
      const nlohmann::json& d = map[direction];
      EXPECT_LE(d["median_m"].get<double>(), d["p90_m"].get<double>()) << direction;
      EXPECT_GE(d["within_2_voxels"].get<double>(), 0.0) << direction;
      EXPECT_LE(d["within_2_voxels"].get<double>(), 1.0) << direction;
    }
    EXPECT_THAT(ReadBytes(out + "/report.html"), HasSubstr("map_estimate.png"));
  }
}

TEST(RunMapTest, AMapWorseThanTheLimitFailsTheRun) {
  // No D435 map is within 1 micrometre at its 90th percentile.
  const std::string scenario = WriteTemporaryFile("run_map_fail.yaml", ScenarioToYaml(Short(1e-6)));
  const auto result = RunDve("run " + scenario + " --out " + ::testing::TempDir() + "run_map_fail");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("FAIL map_accuracy_p90_max_m"));
}

TEST(RunMapTest, TheMapCriterionWithoutMappingIsAConfigurationError) {
  Scenario s = Short(0.1);
  s.mapping.enabled = false;
  const std::string scenario = WriteTemporaryFile("run_map_off.yaml", ScenarioToYaml(s));
  const auto result = RunDve("validate " + scenario);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("pass_criteria.map_accuracy_p90_max_m"));
  EXPECT_THAT(result.output, HasSubstr("mapping.enabled"));
}

}  // namespace
}  // namespace dve
