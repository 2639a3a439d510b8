// End-to-end checks of the `dve` binary: exit codes and what it prints.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/test_utilities/run_dve.h"

namespace {

using ::testing::HasSubstr;
using dve::testing::RunDve;
using dve::testing::WriteTemporaryFile;

TEST(DveCliTest, VersionNamesProjectGitMujocoAndOpencv) {
  const auto r = RunDve("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("dve 0."));
  EXPECT_THAT(r.output, HasSubstr("git "));
  EXPECT_THAT(r.output, HasSubstr("MuJoCo 2."));
  EXPECT_THAT(r.output, HasSubstr("OpenCV 4."));
}

TEST(DveCliTest, HelpWorksOnEverySubcommand) {
  for (const char* arguments : {"--help", "validate --help"}) {
    const auto r = RunDve(arguments);
    EXPECT_EQ(r.exit_code, 0) << arguments;
    EXPECT_THAT(r.output, HasSubstr("Usage")) << arguments;
  }
}

TEST(DveCliTest, ValidatePrintsTheResolvedDefaultScenario) {
  const auto r = RunDve("validate scenarios/rectangle_flight_lowlight.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("name: \"rectangle_flight_lowlight\""));
  EXPECT_THAT(r.output, HasSubstr("gyro_noise_density: 6.11e-05"));
}

TEST(DveCliTest, ValidateRejectsAMisspeltKeyWithExitCode2) {
  const std::string path = WriteTemporaryFile(
      "misspelt.yaml", "name: x\nsensors:\n  imu:\n    gyro_noise_densty: 1e-4\n");
  const auto r = RunDve("validate " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr(path + ":4: sensors.imu.gyro_noise_densty: unknown key"));
}

TEST(DveCliTest, ValidateRejectsANegativeNoiseDensityWithExitCode2) {
  const std::string path = WriteTemporaryFile(
      "negative.yaml", "name: x\nsensors:\n  imu:\n    accel_noise_density: -0.5\n");
  const auto r = RunDve("validate " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output,
              HasSubstr(path + ":4: sensors.imu.accel_noise_density: must be >= 0, got -0.5"));
}

TEST(DveCliTest, UsageErrorsExitWith2) {
  EXPECT_EQ(RunDve("").exit_code, 2);
  EXPECT_EQ(RunDve("no-such-command").exit_code, 2);
  EXPECT_EQ(RunDve("validate").exit_code, 2);
  EXPECT_EQ(RunDve("validate missing.yaml").exit_code, 2);
}

}  // namespace
