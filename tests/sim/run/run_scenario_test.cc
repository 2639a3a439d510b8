// RunScenario ends a run at a divergence, a loss or a crash, scores it up to that moment, and
// says when and why, in memory and in result.json.
#include "sim/run/run_scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/eval/trajectory.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/world/room_generator.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

std::string ReadText(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// The default scenario at 160 x 120 with a gyro bias of about 6 deg/s that the filter is not
// told of (its initial bias sigma is set 100 times smaller, overriding what the IMU's spec would
// give it): it cannot hold attitude. 3 deg/s no longer made it diverge within 30 s once the
// sensor models were corrected.
Scenario BiasedDefault(double lost_error_m) {
  return LoadScenarioFile("scenarios/rectangle_flight_lowlight.yaml",
                          {{"render.width_px", "160"},
                           {"render.height_px", "120"},
                           {"duration_s", "30"},
                           {"sensors.imu.gyro_turn_on_bias_sigma", "0.1"},
                           {"estimator.filter.init.gyro_bias_sigma", "0.001"},
                           {"outcome.lost_error_m", std::to_string(lost_error_m)},
                           {"outcome.detect_crashes", "false"}});
}

RunResult RunInto(const Scenario& scenario, const std::string& name) {
  RunOptions options;
  options.out_dir = ::testing::TempDir() + name;
  std::filesystem::remove_all(options.out_dir);
  return RunScenario(scenario, options);
}

// A generated room lies beside the run, and the recorded scenario rebuilds it byte for byte.
TEST(RunScenarioTest, AGeneratedRoomIsWrittenBesideTheRun) {
  const Scenario s = LoadScenarioFile("scenarios/procedural_room_handheld.yaml",
                                      {{"render.width_px", "160"},
                                       {"render.height_px", "120"},
                                       {"duration_s", "2"}});
  RunInto(s, "run_generated_room");
  const std::string dir = ::testing::TempDir() + "run_generated_room";
  const std::string room = ReadText(dir + "/room.xml");
  EXPECT_EQ(room, GenerateRoom(s.world.generator, ReferencePathSamples(s)).mjcf);
  const Scenario recorded = LoadScenarioFile(dir + "/scenario.yaml");
  EXPECT_TRUE(recorded.world.generator.enabled);
  EXPECT_EQ(GenerateRoom(recorded.world.generator, ReferencePathSamples(recorded)).mjcf, room);
}

TEST(RunScenarioTest, ADivergedRunStopsAndSaysWhenAndWhy) {
  const RunResult r = RunInto(BiasedDefault(0.0), "run_diverged");
  EXPECT_EQ(r.outcome, RunOutcome::kDiverged);
  EXPECT_LT(r.end_t_s, 30.0);
  EXPECT_GT(r.end_t_s, 1.0);  // the estimator starts at the truth and needs time to go wrong
  EXPECT_FALSE(r.reason.empty());
  const std::string dir = ::testing::TempDir() + "run_diverged";
  // Scored up to the stop: the trajectories end there, and the result file says the same.
  const eval::Trajectory estimate =
      eval::ReadTrajectory(dir + "/estimate.tum", eval::TrajectoryFormat::kTum);
  EXPECT_NEAR(ToSeconds(estimate.back().t), r.end_t_s, 0.011);
  const RunResult read = RunResultFromJson(ReadText(dir + "/result.json"), "result.json");
  EXPECT_EQ(read.outcome, RunOutcome::kDiverged);
  EXPECT_EQ(read.reason, r.reason);
  EXPECT_EQ(RunResultToJson(read), RunResultToJson(r));
}

TEST(RunScenarioTest, AnEstimateFarFromTheTruthIsLostBeforeTheFilterNotices) {
  const RunResult r = RunInto(BiasedDefault(0.3), "run_lost");
  EXPECT_EQ(r.outcome, RunOutcome::kLost);
  EXPECT_THAT(r.reason, HasSubstr("> lost_error_m 0.300 m"));
  EXPECT_GT(r.metrics.max_position_error_m, 0.3);
}

TEST(RunScenarioTest, AFlightIntoTheFloorCrashesAndNamesTheGeom) {
  const Scenario s = LoadScenarioFile("scenarios/rectangle_flight_truth.yaml",
                                      {{"reference.rectangle.start", "[-2.4, -0.975, -1.0]"},
                                       {"duration_s", "20"}});
  const RunResult r = RunInto(s, "run_crashed");
  EXPECT_EQ(r.outcome, RunOutcome::kCrashed);
  EXPECT_EQ(r.reason, "touched world geom 'open_floor'");
  EXPECT_LT(r.end_t_s, 20.0);
}

TEST(RunScenarioTest, AFlightThatStartsOnTheFloorIsNoCrash) {
  Scenario s = LoadScenarioFile("scenarios/rectangle_flight_truth.yaml", {{"duration_s", "8"}});
  const RunResult r = RunInto(s, "run_takeoff");
  EXPECT_NE(r.outcome, RunOutcome::kCrashed) << r.reason;
  EXPECT_DOUBLE_EQ(r.end_t_s, 8.0);
}

TEST(RunScenarioTest, TheWrittenScenarioIsTheOneThatRan) {
  Scenario s = BiasedDefault(0.0);
  s.duration_s = 0.5;
  const std::string dir = ::testing::TempDir() + "run_written_scenario";
  RunInto(s, "run_written_scenario");
  const Scenario written = LoadScenarioFile(dir + "/scenario.yaml");
  // The loop replaces the estimator's extrinsics by the vehicle model's camera mounting.
  EXPECT_NE(written.estimator.filter.extrinsics.p_IC_m, s.estimator.filter.extrinsics.p_IC_m);
  EXPECT_EQ(written.render.width_px, 160);
}

}  // namespace
}  // namespace dve
