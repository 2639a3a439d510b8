#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/test_utilities/run_dve.h"

namespace dve {
namespace {

using ::testing::HasSubstr;
using testing::RunDve;
using testing::WriteTemporaryFile;

// A 2 s hover over the open floor, starting at `start`: quick, and its criteria can be made to
// pass or fail.
std::string Hover(const std::string& start, const std::string& criteria) {
  return "name: run_test\nduration_s: 2.0\n"
         "world: {model: models/open_floor.xml, start_p_WB: " + start + "}\n"
         "reference: {kind: hover, hover_position: [0, 0, 1.2]}\n" + criteria;
}

TEST(DveRunTest, FliesAScenarioAndWritesItsRunDirectory) {
  const std::string out = ::testing::TempDir() + "dve_run_pass";
  const std::string scenario = WriteTemporaryFile(
      "run_pass.yaml", Hover("[0, 0, 1.2]", "pass_criteria: {tracking_rms_max_m: 0.5}\n"));
  const auto result = RunDve("run " + scenario + " --out " + out + " --seed 7");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("1. plant"));  // the wiring is printed
  EXPECT_THAT(result.output, HasSubstr("3. control"));
  EXPECT_THAT(result.output, HasSubstr("PASS tracking_rms_max_m"));
  for (const char* file : {"scenario.yaml", "truth.csv", "truth.tum", "reference.tum",
                           "commands.csv", "report.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + file)) << file;
  }
  std::ifstream resolved(out + "/scenario.yaml");
  const std::string text((std::istreambuf_iterator<char>(resolved)), {});
  EXPECT_THAT(text, HasSubstr("seed: 7"));  // --seed overrides, and the run records it
  std::ifstream result_file(out + "/result.json");
  const std::string run_result((std::istreambuf_iterator<char>(result_file)), {});
  EXPECT_THAT(run_result, HasSubstr("\"outcome\": \"pass\""));
  EXPECT_THAT(run_result, HasSubstr("\"seed\": 7"));
}

TEST(DveRunTest, SetOverridesAKeyAndQuietPrintsNothing) {
  const std::string out = ::testing::TempDir() + "dve_run_set";
  const std::string scenario = WriteTemporaryFile(
      "run_set.yaml", Hover("[0, 0, 1.2]", "pass_criteria: {tracking_rms_max_m: 0.5}\n"));
  const auto result =
      RunDve("run " + scenario + " --set duration_s=1.5 --set seed=3 --quiet --out " + out);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(result.output, "");
  std::ifstream result_file(out + "/result.json");
  const std::string run_result((std::istreambuf_iterator<char>(result_file)), {});
  EXPECT_THAT(run_result, HasSubstr("\"end_t_s\": 1.5"));
  EXPECT_THAT(run_result, HasSubstr("\"seed\": 3"));
  EXPECT_THAT(run_result, HasSubstr("\"duration_s=1.5\""));
  const auto misspelt = RunDve("run " + scenario + " --set duration=1.5 --out " + out + "_bad");
  EXPECT_EQ(misspelt.exit_code, 2);
  EXPECT_THAT(misspelt.output, HasSubstr("override duration=1.5: unknown key 'duration' "
                                         "(did you mean 'duration_s'?)"));
}

TEST(DveRunTest, FailedCriteriaExitOne) {
  // Climbing 1.02 m from the floor cannot track the reference within 1 micrometre RMS.
  const std::string scenario = WriteTemporaryFile(
      "run_fail.yaml", Hover("[0, 0, 0.18]", "pass_criteria: {tracking_rms_max_m: 1e-6}\n"));
  const auto result = RunDve("run " + scenario + " --out " + ::testing::TempDir() + "dve_run_fail");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("FAIL tracking_rms_max_m"));
  EXPECT_THAT(result.output, HasSubstr("outcome: criteria_missed at 2.00 s: tracking_rms_max_m"));
}

TEST(DveRunTest, BadScenarioExitsTwoNamingTheKey) {
  const std::string scenario =
      WriteTemporaryFile("run_bad.yaml", "name: bad\nreference: {kind: circle}\n");
  const auto result = RunDve("run " + scenario + " --out " + ::testing::TempDir() + "dve_run_bad");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("reference.kind"));
}

}  // namespace
}  // namespace dve
