// `dve eval-features` and `dve bench features` end to end.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/test_utilities/run_dve.h"

namespace dve::testing {
namespace {

using ::testing::HasSubstr;

std::string ReadFile(const std::string& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

TEST(EvalFeaturesCommandTest, WritesTableCsvPlotAndScenario) {
  const std::string scenario = WriteTemporaryFile("eval_room.yaml", "name: eval_room\n");
  const std::string out = ::testing::TempDir() + "eval_features_out";
  std::filesystem::remove_all(out);
  const DveResult result =
      RunDve("eval-features " + scenario + " --out " + out + " --lights 1 0 --frames 2");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* name : {"eval_features.csv", "eval_features.md", "eval_features.png",
                           "scenario.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + name)) << name;
  }
  const std::string csv = ReadFile(out + "/eval_features.csv");
  EXPECT_THAT(csv, HasSubstr("light_scale,method,frame_pairs,"));
  // Two light levels x eight methods, one pair each.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 8);
  for (const char* method : {"orb", "brand_original", "brand_box", "brand_modified",
                             "brand_box_true_angle", "brand_modified_true_angle", "gamma_1",
                             "gamma_0"}) {
    EXPECT_THAT(csv, HasSubstr(std::string(",") + method + ",1,"));
  }
  const std::string table = ReadFile(out + "/eval_features.md");
  EXPECT_THAT(table, HasSubstr("| 1 |"));
  EXPECT_THAT(table, HasSubstr("| 0 |"));
  EXPECT_THAT(table, HasSubstr("within 80 bits, ratio 1, cross-checked"));
}

TEST(EvalFeaturesCommandTest, MatchingOptionsAreItsOwnAndChecked) {
  const std::string scenario = WriteTemporaryFile("eval_room.yaml", "name: eval_room\n");
  const std::string out = ::testing::TempDir() + "eval_features_match_out";
  std::filesystem::remove_all(out);
  const DveResult result =
      RunDve("eval-features " + scenario + " --out " + out +
             " --lights 1 --frames 2 --max-distance 40 --ratio 0.8 --no-cross-check");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(ReadFile(out + "/eval_features.md"),
              HasSubstr("within 40 bits, ratio 0.8, not cross-checked"));
  const DveResult bad = RunDve("eval-features " + scenario + " --ratio 0");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--ratio"));
  // They are no scenario keys: the loop never matched with them.
  const std::string old_key = WriteTemporaryFile(
      "eval_old_key.yaml", "estimator:\n  features:\n    match:\n      ratio: 0.8\n");
  const DveResult refused = RunDve("eval-features " + old_key);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.output, HasSubstr("estimator.features.match.ratio: unknown key"));
}

TEST(EvalFeaturesCommandTest, BadScenarioIsExitTwoWithItsError) {
  const DveResult missing = RunDve("eval-features no/such/file.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("no/such/file.yaml"));
  const std::string bad = WriteTemporaryFile(
      "eval_bad.yaml", "estimator:\n  features:\n    selection:\n      gamma: 2\n");
  const DveResult invalid = RunDve("eval-features " + bad);
  EXPECT_EQ(invalid.exit_code, 2);
  EXPECT_THAT(invalid.output, HasSubstr("estimator.features.selection.gamma: must be in [0, 1]"));
}

TEST(BenchFeaturesCommandTest, PrintsFrontEndOrbAndRatio) {
  // Only the report's form is checked here; the speed itself is the benchmark's business.
  const DveResult result = RunDve("bench features --repetitions 3 --max-median-ms 100000");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("front end (detect + modified BRAND)"));
  EXPECT_THAT(result.output, HasSubstr("OpenCV ORB detectAndCompute (500)"));
  EXPECT_THAT(result.output, HasSubstr("ratio front end / ORB"));
  EXPECT_THAT(result.output, HasSubstr("100 features"));
}

}  // namespace
}  // namespace dve::testing
