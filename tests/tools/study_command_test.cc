// `dve study` end to end on a 6-run study (tests/data/studies/six_runs.yaml): local runs,
// shards, resuming, refusing a changed study, a study killed mid-way, and runs past their
// timeout.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/test_utilities/run_dve.h"
#include "tests/test_utilities/study_results.h"

namespace dve {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunDve;
using testing::StudyResults;
using testing::ReadBytes;

constexpr const char* kStudy = "tests/data/studies/six_runs.yaml";

std::string Fresh(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  fs::remove_all(dir);
  return dir;
}


TEST(StudyCommandTest, LocalRunsAndTheUnionOfShardsGiveTheSameResults) {
  const std::string local = Fresh("study_local"), sharded = Fresh("study_sharded");
  const auto run = RunDve(std::string("study ") + kStudy + " --jobs 2 --out " + local);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("2 cells x 3 seeds = 6 runs"));
  EXPECT_THAT(run.output, HasSubstr("| rectangle_flight_lowlight illuminance_scale=0.05 | 3 |"));
  for (const char* file : {"study.json", "study.csv", "study.md", "study_boxplots.png",
                           "study.html"}) {
    EXPECT_TRUE(fs::exists(local + "/" + file)) << file;
  }
  const auto first = RunDve(std::string("study ") + kStudy + " --shard 1/2 --out " + sharded);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_THAT(first.output, HasSubstr("shard 1/2 of them: 3"));
  const auto second = RunDve(std::string("study ") + kStudy + " --shard 2/2 --out " + sharded);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  const auto local_results = StudyResults(local);
  EXPECT_EQ(local_results.size(), 6u);
  EXPECT_EQ(local_results, StudyResults(sharded));  // byte for byte
  EXPECT_EQ(RunDve("study report " + sharded).exit_code, 0);
  EXPECT_EQ(ReadBytes(local + "/study.csv"), ReadBytes(sharded + "/study.csv"));

  // Run again: nothing to do.
  const auto again = RunDve(std::string("study ") + kStudy + " --out " + local);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("ran 0 runs (0 ended as timeout or error), 6 were already done"));
}

TEST(StudyCommandTest, RefusesToMixResultsOfAChangedStudyFile) {
  const std::string dir = Fresh("study_changed");
  const std::string changed = ::testing::TempDir() + "six_runs_changed.yaml";
  std::ofstream(changed) << ReadBytes(kStudy) << "description: changed after the first runs\n";
  ASSERT_EQ(RunDve(std::string("study ") + kStudy + " --shard 1/6 --out " + dir).exit_code, 0);
  const auto mixed = RunDve("study " + changed + " --out " + dir);
  EXPECT_EQ(mixed.exit_code, 2) << mixed.output;
  EXPECT_THAT(mixed.output, HasSubstr("holds results of another version of the study"));
  // An incomplete study is not reported as if it were complete.
  const auto report = RunDve("study report " + dir);
  EXPECT_EQ(report.exit_code, 2);
  EXPECT_THAT(report.output, HasSubstr("5 of 6 runs"));
  EXPECT_FALSE(fs::exists(dir + "/study.csv"));
}

TEST(StudyCommandTest, AStudyKilledMidwayCompletesWhenRunAgain) {
  const std::string dir = Fresh("study_killed");
  // The study in its own process group, so that SIGKILL reaches it and the run in flight.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setpgid(0, 0);
    const std::string out = dir;
    ::execl(DVE_BINARY, DVE_BINARY, "study", kStudy, "--jobs", "1", "--out", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  // Kill it once two runs have finished, in the middle of the third.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (StudyResults(dir).size() < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ::kill(-pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::size_t finished_before = StudyResults(dir).size();
  ASSERT_GE(finished_before, 2u);
  ASSERT_LT(finished_before, 6u) << "the study ended before it could be killed";

  const auto resumed = RunDve(std::string("study ") + kStudy + " --jobs 2 --out " + dir);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr(std::to_string(finished_before) + " were already done"));
  const auto results = StudyResults(dir);
  EXPECT_EQ(results.size(), 6u);
  for (const auto& [path, text] : results) {
    EXPECT_THAT(text, HasSubstr("\"schema\": \"dve.run_result\"")) << path;
    EXPECT_THAT(text, ::testing::Not(HasSubstr("\"outcome\": \"error\""))) << path;
  }
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
  }
  EXPECT_THAT(ReadBytes(dir + "/study.csv"), HasSubstr("cell_000,rectangle_flight_lowlight,0.2,3,3,"));
}

TEST(StudyCommandTest, ARunPastItsTimeoutIsKilledAndCounted) {
  const std::string dir = Fresh("study_timeout");
  const std::string study = ::testing::TempDir() + "timeout_study.yaml";
  std::ofstream(study) << "name: timeout_study\n"
                          "scenarios: [scenarios/rectangle_flight_lowlight.yaml]\n"
                          "seeds: [1, 2]\n"
                          "run_timeout_s: 0.2\n";
  const auto result = RunDve("study " + study + " --jobs 2 --out " + dir);
  EXPECT_EQ(result.exit_code, 0) << result.output;  // no success_rate_min: nothing to miss
  EXPECT_THAT(result.output, HasSubstr("ran 2 runs (2 ended as timeout or error)"));
  const auto results = StudyResults(dir);
  ASSERT_EQ(results.size(), 2u);
  for (const auto& [path, text] : results) {
    EXPECT_THAT(text, HasSubstr("\"outcome\": \"timeout\"")) << path;
    EXPECT_THAT(text, HasSubstr("killed after run_timeout_s")) << path;
  }
  EXPECT_THAT(ReadBytes(dir + "/study.csv"), HasSubstr(",0.0000,0.0000,0.0000,0.0000,1.0000,0.0000,"));
}

TEST(StudyCommandTest, ABadStudyFileIsRefusedBeforeAnythingRuns) {
  const std::string study = ::testing::TempDir() + "bad_study.yaml";
  std::ofstream(study) << "name: bad\nscenarios: [scenarios/rectangle_flight_truth.yaml]\n"
                          "seeds: [1]\nsweep:\n  world.lighting.ligth_scale: [1, 0.5]\n";
  const std::string dir = Fresh("study_bad");
  const auto result = RunDve("study " + study + " --out " + dir);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr(":5: sweep.world.lighting.ligth_scale:"));
  EXPECT_THAT(result.output, HasSubstr("did you mean 'light_scale'?"));
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace dve
