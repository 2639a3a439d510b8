#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/test_utilities/run_dve.h"

namespace {

using ::testing::HasSubstr;
using dve::testing::RunDve;

const std::string kGt = "tests/data/eval/fr2_desk_groundtruth.txt";
const std::string kEst = "tests/data/eval/fr2_desk_ORB.txt";

TEST(DveScoreTest, PrintsTheAteOfTheTumReference) {
  const auto r = RunDve("score " + kGt + " " + kEst + " --align se3 --max-diff 0.01");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("pairs 2174"));
  EXPECT_THAT(r.output, HasSubstr("rmse 0.008119"));
}

TEST(DveScoreTest, WritesJsonWhenAsked) {
  const std::string json = ::testing::TempDir() + "score.json";
  const auto r = RunDve("score " + kGt + " " + kEst + " --max-diff 0.01 --lengths 1,2 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::stringstream text;
  text << std::ifstream(json).rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("\"pairs\": 2174"));
  EXPECT_THAT(text.str(), HasSubstr("\"length_m\": 2.0"));
}

bool IsPng(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  char signature[8] = {};
  file.read(signature, 8);
  return file && std::string(signature + 1, 3) == "PNG";
}

TEST(DveScoreTest, DrawsTheTopViewAndAxisErrorFigures) {
  const std::string folder = ::testing::TempDir();
  const auto r = RunDve("score " + kGt + " " + kEst + " --max-diff 0.01 --plots " + folder);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(IsPng(folder + "/top_view.png"));
  EXPECT_TRUE(IsPng(folder + "/axis_error.png"));
  std::stringstream html;
  html << std::ifstream(folder + "/report.html").rdbuf();
  EXPECT_THAT(html.str(), HasSubstr("<td>ATE RMSE [m]</td><td>0.008119</td>"));
}

TEST(DveScoreTest, BadInputExitsWith2AndSaysWhy) {
  auto r = RunDve("score missing.txt " + kEst);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("missing.txt: cannot open"));
  r = RunDve("score " + kGt + " " + kEst + " --align yaw");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("unknown alignment 'yaw'"));
  r = RunDve("score " + kGt + " " + kEst + " --offset 1000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("poses match"));
}

}  // namespace
