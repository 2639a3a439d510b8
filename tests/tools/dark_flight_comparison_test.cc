// The dark rectangle flight (rectangle_flight_dark, 60 s, 640 x 480) as a study over seeds 1-12,
// with the multimodal front end the scenario sets (gamma 0.5) and made vision-only (gamma 1):
// the harness must tell the two apart on their rates, not on one chosen seed.
//
// Measured (`dve study tests/data/studies/dark_flight_comparison.yaml`): the vision-only
// estimator diverged at 7.99 s on all 6 seeds of the earlier study (nothing to track in the
// dark); the multimodal one reached the end of the flight on 3 of 12 (seeds 5, 10, 11; 2 met
// every criterion), 25 % [9 %, 53 %], and was lost on the others after 3.1-27 s. Each
// perturbation of the sensors' noise reshuffles which seeds survive (README, "Which effect
// moves the estimator"), so the bound is on the rate: at 25 % a study of 12 reaches the end at
// least once with probability 0.97.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/test_utilities/run_dve.h"

namespace dve {
namespace {

namespace fs = std::filesystem;
using testing::RunDve;

struct CellRuns {
  int runs = 0;
  int reached_the_end = 0;  ///< outcome pass or criteria_missed
  int stopped_before_10_s = 0;
};

CellRuns Read(const std::string& cell_dir) {
  CellRuns cell;
  for (const auto& entry : fs::directory_iterator(cell_dir)) {
    if (!entry.is_directory()) continue;
    std::ifstream file(entry.path() / "result.json");
    const nlohmann::json result = nlohmann::json::parse(file);
    ++cell.runs;
    const std::string outcome = result["outcome"];
    if (outcome == "pass" || outcome == "criteria_missed") ++cell.reached_the_end;
    if ((outcome == "diverged" || outcome == "lost") && result["end_t_s"] < 10.0) {
      ++cell.stopped_before_10_s;
    }
  }
  return cell;
}

TEST(DarkFlightComparisonTest, MultimodalOutlastsVisionOnlyOnTheRate) {
  const std::string out = ::testing::TempDir() + "dark_flight_comparison";
  fs::remove_all(out);
  const auto study =
      RunDve("study tests/data/studies/dark_flight_comparison.yaml --jobs 2 --out " + out);
  ASSERT_EQ(study.exit_code, 0) << study.output;
  const CellRuns multimodal = Read(out + "/runs/cell_000");
  const CellRuns vision_only = Read(out + "/runs/cell_001");
  ASSERT_EQ(multimodal.runs, 12);
  ASSERT_EQ(vision_only.runs, 12);
  // Vision-only: in the dark the filter runs on the IMU alone until it gives up, on every seed.
  EXPECT_EQ(vision_only.stopped_before_10_s, 12);
  EXPECT_EQ(vision_only.reached_the_end, 0);
  // Multimodal: depth landmarks carry it through the whole flight on some seeds.
  EXPECT_GE(multimodal.reached_the_end, 1);
  EXPECT_GT(multimodal.reached_the_end, vision_only.reached_the_end);
}

}  // namespace
}  // namespace dve
