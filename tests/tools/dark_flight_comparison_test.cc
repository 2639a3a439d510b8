// The dark rectangle flight (rectangle_flight_dark, 60 s, 640 x 480) as a study over seeds 1-8,
// with the multimodal front end the scenario sets (gamma 0.5) and made vision-only (gamma 1):
// the harness must tell the two apart on their rates, not on one chosen seed.
//
// Measured over seeds 1-20 (`dve study` of the scenario, README "Estimator settings,
// measured"): the multimodal estimator meets every criterion on all 20 (100 % [84 %, 100 %]
// Wilson), and so on seeds 1-8. The build before met them on 18 of 20 and reached the end on
// all 20. The vision-only one meets them on none of the 20: it is lost after 15-32 s, with
// nothing to track in the dark. Even at the interval's lower end, 84 %, a study of 8 meets the
// criteria at least 5 times with probability 0.97.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/test_utilities/run_dve.h"
#include "tests/test_utilities/study_results.h"

namespace dve {
namespace {

namespace fs = std::filesystem;
using testing::CellOutcomes;
using testing::ReadCellOutcomes;
using testing::RunDve;

constexpr int kSeeds = 8;
constexpr int kMultimodalReachedTheEndMin = 7;
constexpr int kMultimodalPassedMin = 5;

TEST(DarkFlightComparisonTest, MultimodalBeatsVisionOnlyOnThePassRate) {
  const std::string out = ::testing::TempDir() + "dark_flight_comparison";
  fs::remove_all(out);
  const auto study =
      RunDve("study tests/data/studies/dark_flight_comparison.yaml --jobs 2 --out " + out);
  ASSERT_EQ(study.exit_code, 0) << study.output;
  const CellOutcomes multimodal = ReadCellOutcomes(out + "/runs/cell_000");
  const CellOutcomes vision_only = ReadCellOutcomes(out + "/runs/cell_001");
  ASSERT_EQ(multimodal.runs, kSeeds);
  ASSERT_EQ(vision_only.runs, kSeeds);
  // Vision-only: in the dark the filter runs on the IMU alone until it gives up, on every seed.
  EXPECT_EQ(vision_only.reached_the_end, 0);
  EXPECT_EQ(vision_only.passed, 0);
  // Multimodal: depth landmarks carry it through the flight and meet every criterion on most.
  EXPECT_GE(multimodal.reached_the_end, kMultimodalReachedTheEndMin) << study.output;
  EXPECT_GE(multimodal.passed, kMultimodalPassedMin) << study.output;
  EXPECT_GT(multimodal.passed, vision_only.passed);
}

}  // namespace
}  // namespace dve
