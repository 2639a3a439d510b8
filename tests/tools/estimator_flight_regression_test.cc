// CI runs of the paper's flight, the default scenario (rectangle_flight_lowlight) flown on the
// estimate:
//  - as it stands (60 s, 640 x 480), with the hand-held dark room, over seeds 1-4 each as a
//    study: the regression that fails CI when the estimator's rates get worse;
//  - shortened and at reduced resolution through `dve run`, which checks the outputs and the
//    --video MP4 and that the exit code is the verdict of result.json (its 14 s are too short for the drift
//    criterion, measured 1.61 % against 1.5 %, so this one is expected to fail them).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include <opencv2/videoio.hpp>

#include "sim/scenario/scenario_yaml.h"
#include "tests/test_utilities/run_dve.h"
#include "tests/test_utilities/study_results.h"

namespace dve {
namespace {

using ::testing::HasSubstr;
using testing::CellOutcomes;
using testing::ReadCellOutcomes;
using testing::RunDve;
using testing::WriteTemporaryFile;

// The reduction, stated here and in the test name: 320 x 240 (intrinsics scale with it, since
// fx follows from fov_y_deg) and the first 14 s (take-off and the first long side and corner).
Scenario Reduced() {
  Scenario s = LoadScenarioFile("scenarios/rectangle_flight_lowlight.yaml");
  s.name = "rectangle_flight_lowlight_ci";
  s.render.width_px = 320;
  s.render.height_px = 240;
  s.duration_s = 14.0;
  return s;
}

TEST(EstimatorFlightRegressionTest, TheEstimatorScenariosPassAtTheirMeasuredRates) {
  const std::string out = ::testing::TempDir() + "estimator_scenarios";
  std::filesystem::remove_all(out);
  const auto study =
      RunDve("study tests/data/studies/estimator_scenarios.yaml --jobs 2 --out " + out);
  ASSERT_EQ(study.exit_code, 0) << study.output;
  const CellOutcomes lowlight = ReadCellOutcomes(out + "/runs/cell_000");
  const CellOutcomes handheld = ReadCellOutcomes(out + "/runs/cell_001");
  ASSERT_EQ(lowlight.runs, 4);
  ASSERT_EQ(handheld.runs, 4);
  // Measured over seeds 1-20 (README "Estimator settings, measured"): both scenarios meet
  // their criteria on all 20 (100 % [84 %, 100 %] Wilson), and so on seeds 1-4. The bounds
  // hold for a change that keeps the rates with probability 0.99 (at least two of four even at
  // 84 %) and 0.88 (three of four at 84 %); the build before met the dark room's on 18 of 20.
  EXPECT_GE(lowlight.passed, 2) << study.output;
  EXPECT_GE(handheld.passed, 3) << study.output;
  // The track audit's off share: over seeds 1-20 a mean of 0.063 (default) and 0.071 (dark
  // room), one seed's standard deviation 0.012 and 0.013, at most 0.090 and 0.092; seeds 1-4
  // give 0.059 and 0.070. The bar is 0.10; the build before gave 0.25 and 0.19.
  EXPECT_LE(lowlight.mean_track_audit_off_share, 0.10) << study.output;
  EXPECT_LE(handheld.mean_track_audit_off_share, 0.10) << study.output;
}

TEST(EstimatorFlightRegressionTest, LowLightRectangleAt320x240For14sReportsItsCriteria) {
  const std::string out = ::testing::TempDir() + "estimator_flight_ci";
  std::filesystem::remove_all(out);
  const std::string scenario = WriteTemporaryFile("lowlight_ci.yaml", ScenarioToYaml(Reduced()));
  const auto result = RunDve("run " + scenario + " --video --out " + out);
  std::ifstream result_file(out + "/result.json");
  const nlohmann::json run_result = nlohmann::json::parse(result_file);
  EXPECT_EQ(result.exit_code, run_result["outcome"] == "pass" ? 0 : 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("estimator_fed_flight"));
  for (const char* criterion : {"ate_rmse_max_m", "final_drift_max_percent",
                                "tracking_rms_max_m", "no_divergence"}) {
    EXPECT_THAT(result.output, HasSubstr(std::string(" ") + criterion + ":")) << criterion;
  }
  EXPECT_THAT(result.output, HasSubstr("x real time"));
  for (const char* file : {"truth.tum", "estimate.tum", "frames.csv", "metrics.json",
                           "top_view.png", "axis_error.png", "features.png", "light.png",
                           "report.html"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + file)) << file;
  }
  std::ifstream metrics_file(out + "/metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(metrics_file);
  // 10 Hz over 14 s, t = 0 included; the last frame's stamp (late by the stamp jitter) falls
  // after the run's end, so it never reaches the estimator.
  EXPECT_EQ(metrics["camera_frames"].get<int>(), 140);
  EXPECT_EQ(metrics["pass_criteria"].size(), 4u);

  // The video: one frame per camera frame the estimator got, colour beside depth (the frame
  // of t = 0 too: stamped late, it reaches the estimator after the video has started).
  EXPECT_THAT(result.output, HasSubstr("video: " + out + "/onboard.mp4 (140 frames)"));
  EXPECT_FALSE(std::filesystem::exists(out + "/onboard.partial.mp4"));
  cv::VideoCapture video(out + "/onboard.mp4");
  ASSERT_TRUE(video.isOpened());
  cv::Mat frame;
  int frames = 0;
  while (video.read(frame)) {
    EXPECT_EQ(frame.cols, 2 * 320);
    EXPECT_EQ(frame.rows, 240);
    ++frames;
  }
  EXPECT_EQ(frames, 140);
}

}  // namespace
}  // namespace dve
