// `dve study --slurm` on a real single-node Slurm (munged, slurmctld and slurmd from Debian,
// started and stopped by tests/tools/single_node_slurm.sh): the array job's results are
// byte-identical to the same study run locally and to the union of --shard 1/2 and 2/2, and the
// dependent report job aggregates them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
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

class SlurmStudyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cluster_ = ::testing::TempDir() + "single_node_slurm";
    const int started = std::system(("bash tests/tools/single_node_slurm.sh start " + cluster_).c_str());
    ASSERT_EQ(started, 0) << "could not start the single-node Slurm (see the message above)";
    ::setenv("SLURM_CONF", (cluster_ + "/slurm.conf").c_str(), 1);
  }
  void TearDown() override {
    std::system(("bash tests/tools/single_node_slurm.sh stop " + cluster_).c_str());
    ::unsetenv("SLURM_CONF");
  }
  std::string cluster_;
};

TEST_F(SlurmStudyTest, AnArrayJobGivesTheResultsOfALocalAndOfAShardedStudy) {
  const std::string slurm = ::testing::TempDir() + "study_slurm";
  const std::string local = ::testing::TempDir() + "study_slurm_local";
  const std::string sharded = ::testing::TempDir() + "study_slurm_sharded";
  for (const std::string& dir : {slurm, local, sharded}) fs::remove_all(dir);

  const auto submitted =
      RunDve(std::string("study ") + kStudy + " --slurm --max-parallel 2 --out " + slurm);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  EXPECT_THAT(submitted.output, HasSubstr("submitted 6 runs as Slurm array job"));
  // Meanwhile, the same study here, whole and in two shards.
  ASSERT_EQ(RunDve(std::string("study ") + kStudy + " --jobs 1 --out " + local).exit_code, 0);
  ASSERT_EQ(RunDve(std::string("study ") + kStudy + " --shard 1/2 --out " + sharded).exit_code, 0);
  ASSERT_EQ(RunDve(std::string("study ") + kStudy + " --shard 2/2 --out " + sharded).exit_code, 0);

  // The report job writes study.csv once every array task has ended.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  while (!fs::exists(slurm + "/study.csv") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  ASSERT_TRUE(fs::exists(slurm + "/study.csv")) << "the report job did not run";
  const auto slurm_results = StudyResults(slurm);
  EXPECT_EQ(slurm_results.size(), 6u);
  EXPECT_EQ(slurm_results, StudyResults(local));
  EXPECT_EQ(slurm_results, StudyResults(sharded));
  EXPECT_EQ(ReadBytes(slurm + "/study.csv"), ReadBytes(local + "/study.csv"));
  EXPECT_THAT(ReadBytes(slurm + "/slurm/array.sbatch"), HasSubstr("#SBATCH --array=0-5%2"));
}

}  // namespace
}  // namespace dve
