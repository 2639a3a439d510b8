// End-to-end checks of `dve calibrate dark-noise`, `dve sensors` and `dve bench sensors`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/test_utilities/run_dve.h"

namespace {

using ::testing::HasSubstr;
using dve::testing::RunDve;
using dve::testing::WriteTemporaryFile;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The default world is the dark room; a small image keeps the renders quick on llvmpipe.
const char* kDarkRoom =
    "name: dark_room_small\nrender: {width_px: 160, height_px: 120}\n";

TEST(SensorCommandsTest, DarkNoiseCalibrationPrintsAndWritesTheSameIdn) {
  const std::string scenario = WriteTemporaryFile("dark_room_small.yaml", kDarkRoom);
  const std::string out = ::testing::TempDir() + "dark_noise.yaml";
  const auto r = RunDve("calibrate dark-noise " + scenario + " --frames 3 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Lights off: no photons reach the sensor, so all of I_DN is the camera's dark noise.
  EXPECT_THAT(r.output, HasSubstr("light level 0 (no photons reach the sensor)"));
  std::smatch printed;
  ASSERT_TRUE(std::regex_search(r.output, printed, std::regex("I_DN = ([0-9.]+) DN"))) << r.output;
  const std::string file = ReadFile(out);
  EXPECT_THAT(file, HasSubstr("estimator:\n  features:\n    brand:\n      dark_noise_intensity: " +
                              printed[1].str() + "\n"));
  // The preset's dark frame: raw mean 68.4 DN over a 64 DN black level with 19 DN noise (12
  // bits), so after black-level subtraction and sRGB encoding the grey mean is a few DN, never 0.
  const double i_dn = std::stod(printed[1].str());
  EXPECT_GT(i_dn, 1.0);
  EXPECT_LT(i_dn, 20.0);

  // The same scenario and seed give the same file, byte for byte.
  const std::string again = ::testing::TempDir() + "dark_noise_again.yaml";
  ASSERT_EQ(RunDve("calibrate dark-noise " + scenario + " --frames 3 --out " + again).exit_code, 0);
  EXPECT_EQ(ReadFile(again), file);
}

TEST(SensorCommandsTest, DarkNoiseCalibrationRejectsABadScenario) {
  const std::string scenario = WriteTemporaryFile(
      "bad_camera.yaml", "name: x\nsensors:\n  camera:\n    analog_gain: -1\n");
  const auto r = RunDve("calibrate dark-noise " + scenario);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("sensors.camera.analog_gain: must be in [0.001, 10000], got -1"));
  EXPECT_EQ(RunDve("calibrate dark-noise no/such/file.yaml").exit_code, 2);
}

TEST(SensorCommandsTest, SensorsWritesEveryImage) {
  const std::string scenario = WriteTemporaryFile("dark_room_small_2.yaml", kDarkRoom);
  const std::string out = ::testing::TempDir() + "sensors_preview";
  const auto r = RunDve("sensors " + scenario + " --out " + out + " --illuminance-scales 1,0.01");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"render.png", "camera_scale_1.png", "camera_scale_0.01.png",
                           "depth_true_preview.png", "depth_noisy_preview.png", "depth_noisy.png",
                           "depth_fate.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + name)) << name;
  }
  EXPECT_THAT(r.output, HasSubstr("left band"));
  EXPECT_THAT(r.output, HasSubstr("shadow"));
}

TEST(SensorCommandsTest, SensorsExposesTheRenderWhileMoving) {
  // The D435's colour camera by default: exposed over 30 ms, rows read out in turn.
  const std::string scenario = WriteTemporaryFile("dark_room_small_3.yaml", kDarkRoom);
  const auto exposed_render = [](const std::string& scenario_file, const std::string& out) {
    const auto r = RunDve("sensors " + scenario_file + " --out " + out +
                          " --illuminance-scales 1 --velocity 0,0.5,0 --yaw-rate 20");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("render_exposed.png"));
    const cv::Mat render = cv::imread(out + "/render.png", cv::IMREAD_UNCHANGED);
    const cv::Mat exposed = cv::imread(out + "/render_exposed.png", cv::IMREAD_UNCHANGED);
    EXPECT_FALSE(render.empty());
    EXPECT_EQ(exposed.size(), render.size());
    return cv::norm(render, exposed, cv::NORM_L1);
  };
  EXPECT_GT(exposed_render(scenario, ::testing::TempDir() + "sensors_moving"), 0.0);  // smeared
  // A global shutter without smear leaves the render as it was, whatever the motion.
  const std::string sharp = WriteTemporaryFile(
      "dark_room_small_4.yaml",
      std::string(kDarkRoom) +
          "sensors:\n  camera_timing: {motion_blur: false, row_readout_s: 0}\n");
  EXPECT_EQ(exposed_render(sharp, ::testing::TempDir() + "sensors_moving_sharp"), 0.0);
  EXPECT_EQ(RunDve("sensors " + scenario + " --out " + ::testing::TempDir() +
                   "sensors_moving --velocity 1,2")
                .exit_code,
            2);
}

TEST(SensorCommandsTest, BenchSensorsReportsTheMedians) {
  const auto r = RunDve("bench sensors --frames 3 --target-ms 100000");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("camera + depth"));
  EXPECT_THAT(r.output, HasSubstr("met"));
  const auto pitching = RunDve("bench sensors --frames 1 --target-ms 100000 --pitch-rate 11.5");
  EXPECT_EQ(pitching.exit_code, 0) << pitching.output;
  EXPECT_THAT(pitching.output, HasSubstr("pitch 11.5 deg/s"));
  EXPECT_EQ(RunDve("bench sensors --pitch-rate fast").exit_code, 2);
}

TEST(SensorCommandsTest, HelpWorks) {
  for (const char* arguments : {"calibrate --help", "calibrate dark-noise --help", "sensors --help",
                                "bench sensors --help"}) {
    const auto r = RunDve(arguments);
    EXPECT_EQ(r.exit_code, 0) << arguments;
    EXPECT_THAT(r.output, HasSubstr("Usage")) << arguments;
  }
}

}  // namespace
