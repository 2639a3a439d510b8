// `dve render` and `dve bench render` end to end.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "tests/test_utilities/run_dve.h"

namespace dve::testing {
namespace {

using ::testing::HasSubstr;

TEST(RenderCommandTest, WritesColourDepthAndPreview) {
  const std::string scenario = WriteTemporaryFile(
      "render_dim.yaml", "name: dim_room\nworld:\n  lighting:\n    light_scale: 0.05\n");
  const std::string out = ::testing::TempDir() + "render_out";
  std::filesystem::remove_all(out);
  const DveResult result = RunDve("render " + scenario + " --out " + out + " --frames 2");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* name : {"rgb_000000.png", "rgb_000001.png", "depth_000001.png",
                           "depth_preview_000001.png", "frames.json", "scenario.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + name)) << name;
  }
  const cv::Mat rgb = cv::imread(out + "/rgb_000000.png", cv::IMREAD_UNCHANGED);
  const cv::Mat depth = cv::imread(out + "/depth_000000.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(rgb.type(), CV_8UC3);
  ASSERT_EQ(depth.type(), CV_16UC1);
  EXPECT_EQ(depth.size(), cv::Size(640, 480));
  // Looking east from the room centre the far wall is 3.8 m - 0.13 m (camera offset) away;
  // furniture is nearer, nothing is further than the 9 m diagonal.
  const double centre_mm = depth.at<unsigned short>(240, 320);
  EXPECT_GT(centre_mm, 500.0);
  EXPECT_LE(centre_mm, 3670.0 + 1.0);  // 1 mm: rounding to whole millimetres
  std::stringstream index;
  index << std::ifstream(out + "/frames.json").rdbuf();
  EXPECT_THAT(index.str(), HasSubstr("\"t_ns\": 100000000"));  // the second frame at 10 Hz
}

TEST(RenderCommandTest, BadWorldInputIsExitTwoWithTheKey) {
  const std::string missing = WriteTemporaryFile(
      "render_missing.yaml", "name: m\nworld:\n  model: models/no_such_room.xml\n");
  DveResult result = RunDve("render " + missing + " --out " + ::testing::TempDir() + "x");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("world.model: file 'models/no_such_room.xml' not found"));

  const std::string unknown_light = WriteTemporaryFile(
      "render_light.yaml", "name: m\nworld:\n  lighting:\n    lights:\n      - {name: lamp_x}\n");
  result = RunDve("render " + unknown_light + " --out " + ::testing::TempDir() + "x");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("world.lighting.lights[0].name: no light 'lamp_x' in the "
                                       "model (lights: light_ne, light_se, light_nw, light_sw"));
}

TEST(RenderCommandTest, BenchPrintsBothLoopsAndTheRatio) {
  const DveResult result = RunDve("bench render --frames 2");
  // The verdict depends on the machine's timing, so either exit code is a valid outcome here;
  // what is tested is that both loops run and the ratio is reported.
  EXPECT_TRUE(result.exit_code == 0 || result.exit_code == 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("bare mjr_render+mjr_readPixels"));
  EXPECT_THAT(result.output, HasSubstr("ratio"));
}

}  // namespace
}  // namespace dve::testing
