// Determinism of `dve run` on the default scenario (README, Determinism). The same seed twice
// writes byte-identical run directories, file for file, figures included. Another seed changes
// the noise (every sensor-driven file differs) but not the scenario's structure: the same files,
// the same CSV headers, rows and timestamps, the same reference, and a resolved scenario that
// differs in its seed only. The three runs go in parallel, which determinism must survive too.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_utilities/run_dve.h"

namespace dve {
namespace {

namespace fs = std::filesystem;
using testing::RunDve;

constexpr const char* kScenario = "scenarios/rectangle_flight_lowlight.yaml";

std::string ReadFile(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// Every file of a run directory, by its path inside it, with its bytes.
std::map<std::string, std::string> Files(const fs::path& directory) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(directory)) {
    if (entry.is_regular_file()) {
      files[fs::relative(entry.path(), directory).string()] = ReadFile(entry.path());
    }
  }
  return files;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string FirstField(const std::string& line) {
  return line.substr(0, line.find_first_of(", "));
}

class DeterminismTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string base = ::testing::TempDir() + "determinism_";
    auto run = [&](const std::string& name, int seed) {
      return std::async(std::launch::async, [=] {
        return RunDve(std::string("run ") + kScenario + " --seed " + std::to_string(seed) +
                      " --out " + base + name);
      });
    };
    auto a = run("seed1_a", 1), b = run("seed1_b", 1), c = run("seed2", 2);
    for (auto* future : {&a, &b, &c}) {
      const testing::DveResult result = future->get();
      ASSERT_TRUE(result.exit_code == 0 || result.exit_code == 1) << result.output;
    }
    seed1_a_ = new std::map<std::string, std::string>(Files(base + "seed1_a"));
    seed1_b_ = new std::map<std::string, std::string>(Files(base + "seed1_b"));
    seed2_ = new std::map<std::string, std::string>(Files(base + "seed2"));
  }
  static void TearDownTestSuite() {
    delete seed1_a_;
    delete seed1_b_;
    delete seed2_;
  }

  static std::map<std::string, std::string>* seed1_a_;
  static std::map<std::string, std::string>* seed1_b_;
  static std::map<std::string, std::string>* seed2_;
};

std::map<std::string, std::string>* DeterminismTest::seed1_a_ = nullptr;
std::map<std::string, std::string>* DeterminismTest::seed1_b_ = nullptr;
std::map<std::string, std::string>* DeterminismTest::seed2_ = nullptr;

TEST_F(DeterminismTest, SameSeedWritesByteIdenticalFiles) {
  ASSERT_NE(seed1_a_, nullptr);
  // The run's results, figures and report, all of them.
  for (const char* name : {"scenario.yaml", "truth.csv", "estimate.tum", "frames.csv",
                           "report.json", "metrics.json", "top_view.png", "report.html"}) {
    EXPECT_EQ(seed1_a_->count(name), 1u) << name;
  }
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, bytes] : *seed1_a_) names_a.push_back(name);
  for (const auto& [name, bytes] : *seed1_b_) names_b.push_back(name);
  ASSERT_EQ(names_a, names_b);
  for (const auto& [name, bytes] : *seed1_a_) {
    EXPECT_FALSE(bytes.empty()) << name;
    EXPECT_TRUE(bytes == seed1_b_->at(name)) << name << " differs between two runs of seed 1";
  }
}

TEST_F(DeterminismTest, AnotherSeedChangesTheNoiseNotTheStructure) {
  ASSERT_NE(seed2_, nullptr);
  std::vector<std::string> names_1, names_2;
  for (const auto& [name, bytes] : *seed1_a_) names_1.push_back(name);
  for (const auto& [name, bytes] : *seed2_) names_2.push_back(name);
  ASSERT_EQ(names_1, names_2);

  // Noise: what the sensors and the estimator produced differs.
  for (const char* name : {"estimate.tum", "estimate.csv", "frames.csv", "truth.csv"}) {
    EXPECT_NE(seed1_a_->at(name), seed2_->at(name)) << name << " did not change with the seed";
  }
  // Structure: the reference is not random at all.
  for (const char* name : {"reference.csv", "reference.tum"}) {
    EXPECT_EQ(seed1_a_->at(name), seed2_->at(name)) << name;
  }
  // Every table has the same header, rows and timestamps.
  for (const auto& [name, bytes] : *seed1_a_) {
    if (fs::path(name).extension() != ".csv" && fs::path(name).extension() != ".tum") continue;
    const std::vector<std::string> rows_1 = Lines(bytes), rows_2 = Lines(seed2_->at(name));
    ASSERT_EQ(rows_1.size(), rows_2.size()) << name;
    ASSERT_FALSE(rows_1.empty()) << name;
    EXPECT_EQ(rows_1[0], rows_2[0]) << name << ": header";
    // frames.csv holds the estimator's frame stamps, which carry the seed's stamp jitter
    // (under 1 ms): they agree to the millisecond.
    const bool to_the_ms = name == "frames.csv";
    const auto stamp = [to_the_ms](const std::string& row) {
      const std::string field = FirstField(row);
      return to_the_ms ? field.substr(0, field.find('.') + 4) : field;
    };
    for (std::size_t i = 1; i < rows_1.size(); ++i) {
      ASSERT_EQ(stamp(rows_1[i]), stamp(rows_2[i])) << name << " row " << i;
    }
  }
  // The resolved scenario differs in its seed line only.
  const std::vector<std::string> yaml_1 = Lines(seed1_a_->at("scenario.yaml"));
  const std::vector<std::string> yaml_2 = Lines(seed2_->at("scenario.yaml"));
  ASSERT_EQ(yaml_1.size(), yaml_2.size());
  std::vector<std::string> differing;
  for (std::size_t i = 0; i < yaml_1.size(); ++i) {
    if (yaml_1[i] != yaml_2[i]) differing.push_back(yaml_1[i] + " | " + yaml_2[i]);
  }
  EXPECT_THAT(differing, ::testing::ElementsAre("seed: 1 | seed: 2"));
}

}  // namespace
}  // namespace dve
