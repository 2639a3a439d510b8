// The dark rectangle flight (rectangle_flight_dark, 60 s, 640 x 480, the file's seed) flown on
// the estimate twice through RunScenario: with the multimodal front end the scenario sets
// (gamma 0.5), which must meet every criterion, and with the same scenario made vision-only
// (gamma 1), which must not. Both at once show the harness tells the two estimators apart.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sim/run/run_scenario.h"
#include "sim/scenario/scenario_yaml.h"

namespace dve {
namespace {

RunResult RunInto(const Scenario& scenario, const std::string& name) {
  RunOptions options;
  options.out_dir = ::testing::TempDir() + name;
  std::filesystem::remove_all(options.out_dir);
  return RunScenario(scenario, options);
}

constexpr const char* kScenario = "scenarios/rectangle_flight_dark.yaml";
constexpr const char* kCriteria[] = {"tracking_rms_max_m", "ate_rmse_max_m",
                                     "final_drift_max_percent", "no_divergence"};

TEST(DarkFlightComparisonTest, MultimodalEstimatorMeetsEveryCriterion) {
  const Scenario scenario = LoadScenarioFile(kScenario);
  ASSERT_DOUBLE_EQ(scenario.estimator.features.selection.gamma, 0.5);
  const RunResult result = RunInto(scenario, "dark_flight_multimodal");
  EXPECT_EQ(result.outcome, RunOutcome::kPass) << result.reason;
  ASSERT_EQ(result.criteria.size(), std::size(kCriteria));
  for (std::size_t i = 0; i < result.criteria.size(); ++i) {
    EXPECT_EQ(result.criteria[i].name, kCriteria[i]);
    EXPECT_TRUE(result.criteria[i].passed) << kCriteria[i] << ": " << result.criteria[i].measured;
  }
}

TEST(DarkFlightComparisonTest, VisionOnlyEstimatorFailsTheSameFlight) {
  Scenario vision_only = LoadScenarioFile(kScenario);
  vision_only.estimator.features.selection.gamma = 1.0;
  const RunResult result = RunInto(vision_only, "dark_flight_vision_only");
  // Without depth keypoints nothing is tracked in the dark: the filter runs on the IMU alone
  // until its uncertainty explodes (or its estimate strays beyond outcome.lost_error_m), and
  // the run stops there.
  EXPECT_TRUE(result.outcome == RunOutcome::kDiverged || result.outcome == RunOutcome::kLost)
      << OutcomeName(result.outcome) << ": " << result.reason;
  EXPECT_LT(result.end_t_s, vision_only.duration_s);
}

}  // namespace
}  // namespace dve
