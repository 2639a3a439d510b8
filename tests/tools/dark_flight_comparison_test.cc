// The dark rectangle flight (rectangle_flight_dark, 60 s, 640 x 480, the file's seed) flown on
// the estimate twice through `dve run`: with the multimodal front end the scenario sets
// (gamma 0.5), which must meet every criterion, and with the same scenario made vision-only
// (gamma 1), which must not. Both at once show the harness tells the two estimators apart.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sim/scenario/scenario_yaml.h"
#include "tests/test_utilities/run_dve.h"

namespace dve {
namespace {

using ::testing::HasSubstr;
using testing::RunDve;
using testing::WriteTemporaryFile;

constexpr const char* kScenario = "scenarios/rectangle_flight_dark.yaml";
constexpr const char* kCriteria[] = {"ate_rmse_max_m", "final_drift_max_percent",
                                     "tracking_rms_max_m", "no_divergence"};

TEST(DarkFlightComparisonTest, MultimodalEstimatorMeetsEveryCriterion) {
  ASSERT_DOUBLE_EQ(LoadScenarioFile(kScenario).estimator.features.selection.gamma, 0.5);
  const std::string out = ::testing::TempDir() + "dark_flight_multimodal";
  std::filesystem::remove_all(out);
  const auto result = RunDve(std::string("run ") + kScenario + " --out " + out);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  for (const char* criterion : kCriteria) {
    EXPECT_THAT(result.output, HasSubstr(std::string("PASS ") + criterion + ":")) << criterion;
  }
}

TEST(DarkFlightComparisonTest, VisionOnlyEstimatorFailsTheSameFlight) {
  Scenario vision_only = LoadScenarioFile(kScenario);
  vision_only.estimator.features.selection.gamma = 1.0;
  const std::string scenario =
      WriteTemporaryFile("dark_flight_vision_only.yaml", ScenarioToYaml(vision_only));
  const std::string out = ::testing::TempDir() + "dark_flight_vision_only";
  std::filesystem::remove_all(out);
  const auto result = RunDve("run " + scenario + " --out " + out);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  // Without depth keypoints nothing is tracked in the dark: the filter runs on the IMU alone
  // until its uncertainty explodes, and the position criteria fail with it.
  for (const char* criterion : {"ate_rmse_max_m", "tracking_rms_max_m", "no_divergence"}) {
    EXPECT_THAT(result.output, HasSubstr(std::string("FAIL ") + criterion + ":")) << criterion;
  }
}

}  // namespace
}  // namespace dve
