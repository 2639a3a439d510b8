// The dark rectangle flight (rectangle_flight_dark, 60 s, 640 x 480) as a study over seeds 1-6,
// with the multimodal front end the scenario sets (gamma 0.5) and made vision-only (gamma 1):
// the harness must tell the two apart on their rates, not on one chosen seed.
//
// Measured on this build (`dve study tests/data/studies/dark_flight_comparison.yaml`): the
// vision-only estimator diverged at 7.99 s on all 6 seeds (nothing to track in the dark); the
// multimodal one reached the end of the flight on 3 of 6 (1 of them meeting every criterion)
// and was lost on the others, after 2.4-8 s. The thresholds below leave one seed of margin.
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
  ASSERT_EQ(multimodal.runs, 6);
  ASSERT_EQ(vision_only.runs, 6);
  // Vision-only: in the dark the filter runs on the IMU alone until it gives up, on every seed.
  EXPECT_EQ(vision_only.stopped_before_10_s, 6);
  EXPECT_EQ(vision_only.reached_the_end, 0);
  // Multimodal: depth landmarks carry it through the whole flight on at least a third of them.
  EXPECT_GE(multimodal.reached_the_end, 2);
  EXPECT_GT(multimodal.reached_the_end, vision_only.reached_the_end);
}

}  // namespace
}  // namespace dve
