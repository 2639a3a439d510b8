#include "sim/study/study_plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "sim/study/study_folder.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

constexpr const char* kSixRuns = "tests/data/studies/six_runs.yaml";

TEST(StudyPlanTest, ExpandsCellsAndSeedsInFileOrder) {
  const StudyPlan plan = PlanStudy(kSixRuns);
  ASSERT_EQ(plan.cells.size(), 2u);
  ASSERT_EQ(plan.runs.size(), 6u);
  EXPECT_EQ(plan.cells[0].label, "rectangle_flight_lowlight illuminance_scale=0.2");
  EXPECT_EQ(plan.cells[1].label, "rectangle_flight_lowlight illuminance_scale=0.05");
  // Every run of a cell carries the study's `set`, then its sweep value.
  ASSERT_EQ(plan.cells[1].overrides.size(), 4u);
  EXPECT_EQ(plan.cells[1].overrides.back().key_path, "sensors.camera.illuminance_scale");
  EXPECT_EQ(plan.runs[4].cell, 1);
  EXPECT_EQ(plan.runs[4].seed, 2u);
  EXPECT_EQ(plan.runs[4].dir, "runs/cell_001/seed_0002");
}

TEST(StudyPlanTest, TheGridPutsTheFirstAxisOutermost) {
  const StudyPlan plan = PlanStudy("scenarios/studies/darkness_sweep.yaml");
  ASSERT_EQ(plan.cells.size(), 15u);
  EXPECT_EQ(plan.runs.size(), 150u);
  EXPECT_EQ(plan.cells[1].sweep_values[0].second, "1.0");
  EXPECT_EQ(plan.cells[1].sweep_values[1].second, "0.5");
  EXPECT_EQ(plan.cells[3].sweep_values[0].second, "0.3");
  EXPECT_EQ(plan.cells[3].sweep_values[1].second, "0.0");
}

TEST(StudyPlanTest, ShardsPartitionThePlan) {
  const StudyPlan plan = PlanStudy("scenarios/studies/darkness_sweep.yaml");
  std::set<int> seen;
  for (int shard = 1; shard <= 7; ++shard) {
    for (const PlannedRun& run : ShardOf(plan, shard, 7)) {
      EXPECT_TRUE(seen.insert(run.index).second) << run.index;
    }
  }
  EXPECT_EQ(seen.size(), plan.runs.size());
  EXPECT_THROW(ShardOf(plan, 0, 2), std::invalid_argument);
  EXPECT_THROW(ShardOf(plan, 3, 2), std::invalid_argument);
}

TEST(StudyFolderTest, RefusesAnotherStudyOrBuildAndAFolderThatIsNotAStudy) {
  const std::string dir = ::testing::TempDir() + "study_folder_test";
  std::filesystem::remove_all(dir);
  const StudyPlan plan = PlanStudy(kSixRuns);
  PrepareStudyFolder(ManifestOf(plan, "build_a"), dir);
  PrepareStudyFolder(ManifestOf(plan, "build_a"), dir);  // the same study again: resumes
  EXPECT_EQ(ReadStudyManifest(dir).runs.size(), 6u);
  try {
    PrepareStudyFolder(ManifestOf(plan, "build_b"), dir);
    ADD_FAILURE() << "another build was accepted";
  } catch (const StudyFolderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("another build of dve"));
  }
  StudyPlan changed = plan;
  changed.study_hash ^= 1;
  try {
    PrepareStudyFolder(ManifestOf(changed, "build_a"), dir);
    ADD_FAILURE() << "another study file was accepted";
  } catch (const StudyFolderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("another version of the study"));
  }
  const std::string other = ::testing::TempDir() + "not_a_study";
  std::filesystem::create_directories(other);
  std::ofstream(other + "/notes.txt") << "mine\n";
  EXPECT_THROW(PrepareStudyFolder(ManifestOf(plan, "build_a"), other), StudyFolderError);
}

TEST(StudyFolderTest, ACorruptResultIsNotAFinishedRun) {
  const std::string dir = ::testing::TempDir() + "study_folder_corrupt";
  std::filesystem::remove_all(dir);
  const StudyPlan plan = PlanStudy(kSixRuns);
  const StudyManifest manifest = ManifestOf(plan, "build_a");
  PrepareStudyFolder(manifest, dir);
  const PlannedRun& run = plan.runs[0];
  std::filesystem::create_directories(dir + "/" + run.dir);
  std::ofstream(dir + "/" + run.dir + "/result.json") << "{\"schema\": \"dve.run_res";
  EXPECT_FALSE(FinishedResult(dir, manifest, run).has_value());
}

}  // namespace
}  // namespace dve
