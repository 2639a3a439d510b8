// Study files are read as strictly as scenarios, and every cell's scenario is checked with its
// overrides before anything runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/scenario/study_config.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

std::string WriteStudy(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadStudyFile(WriteStudy("study_under_test.yaml", text));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

constexpr const char* kBase =
    "name: s\nscenarios: [scenarios/rectangle_flight_truth.yaml]\n";

TEST(StudyYamlTest, TheShippedStudiesLoad) {
  const StudyConfig seeds = LoadStudyFile("scenarios/studies/seed_robustness.yaml");
  EXPECT_EQ(seeds.scenarios.size(), 3u);
  EXPECT_EQ(seeds.seeds.size(), 20u);
  EXPECT_EQ(seeds.success_rate_min, 0.9);
  const StudyConfig darkness = LoadStudyFile("scenarios/studies/darkness_sweep.yaml");
  ASSERT_EQ(darkness.sweep.size(), 2u);
  EXPECT_EQ(darkness.sweep[0].key_path, "sensors.camera.illuminance_scale");
  EXPECT_EQ(darkness.sweep[0].values_yaml.size(), 5u);
  EXPECT_EQ(darkness.sweep[1].values_yaml.size(), 3u);
  EXPECT_EQ(darkness.set.size(), 2u);
}

// The estimator settings' studies (README "Estimator settings"): each loads with every cell's
// scenario, over seeds 1-20.
TEST(StudyYamlTest, TheEstimatorSettingsStudiesLoad) {
  int studies = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator("scenarios/studies/estimator_settings")) {
    SCOPED_TRACE(entry.path().string());
    const StudyConfig study = LoadStudyFile(entry.path().string());
    EXPECT_GE(study.scenarios.size(), 1u);
    EXPECT_EQ(study.seeds.size(), 20u);
    ++studies;
  }
  EXPECT_GE(studies, 2);
}

TEST(StudyYamlTest, SeedsAreAListOrARange) {
  const StudyConfig range =
      LoadStudyFile(WriteStudy("range.yaml", std::string(kBase) + "seeds: {from: 3, to: 6}\n"));
  EXPECT_EQ(range.seeds, (std::vector<std::uint64_t>{3, 4, 5, 6}));
  const StudyConfig list =
      LoadStudyFile(WriteStudy("list.yaml", std::string(kBase) + "seeds: [42, 7]\n"));
  EXPECT_EQ(list.seeds, (std::vector<std::uint64_t>{42, 7}));
  EXPECT_THAT(ErrorOf(std::string(kBase) + "seeds: [1, 1]\n"),
              HasSubstr(":3: seeds[1]: seed listed twice"));
  EXPECT_THAT(ErrorOf(std::string(kBase) + "seeds: {from: 5, to: 2}\n"),
              HasSubstr("seeds.to: must be >= seeds.from (5)"));
  EXPECT_THAT(ErrorOf(std::string(kBase) + "seeds: {from: 1, too: 2}\n"),
              HasSubstr("seeds.too: unknown key (did you mean 'to'?)"));
}

TEST(StudyYamlTest, UnknownMissingAndOutOfRangeKeysAreNamedWithTheirLine) {
  EXPECT_THAT(ErrorOf(std::string(kBase) + "seeds: [1]\ncriteria: {succes_rate_min: 1}\n"),
              HasSubstr(":4: criteria.succes_rate_min: unknown key (did you mean "
                        "'success_rate_min'?)"));
  EXPECT_THAT(ErrorOf(std::string(kBase) + "seeds: [1]\ncriteria: {success_rate_min: 2}\n"),
              HasSubstr("criteria.success_rate_min: must be in [0, 1]"));
  EXPECT_THAT(ErrorOf("name: s\nseeds: [1]\n"), HasSubstr("scenarios: missing"));
  EXPECT_THAT(ErrorOf(std::string(kBase) + "seeds: [1]\nsweeps: {}\n"),
              HasSubstr("sweeps: unknown key (did you mean 'sweep'?)"));
  EXPECT_THAT(ErrorOf("name: s\n  bad: [\n"), HasSubstr("malformed YAML"));
  // A list as a key (YAML's `?`) was an uncaught yaml-cpp conversion error (found by fuzzing).
  EXPECT_THAT(ErrorOf(std::string(kBase) + "seeds: [1]\nset:\n  ? [a, b]\n  : 1\n"),
              HasSubstr(":5: set: keys must be names, got a key that is a list"));
}

TEST(StudyYamlTest, ASweepValueTheScenarioRefusesFailsBeforeAnythingRuns) {
  EXPECT_THAT(ErrorOf(std::string(kBase) +
                      "seeds: [1]\nsweep:\n  reference.rectangle.speed_m_s: [0.5, -1]\n"),
              HasSubstr(":5: sweep.reference.rectangle.speed_m_s: "));
  EXPECT_THAT(ErrorOf(std::string(kBase) +
                      "seeds: [1]\nsweep:\n  reference.rectangle.sped_m_s: [0.5]\n"),
              HasSubstr("did you mean 'speed_m_s'?"));
  EXPECT_THAT(ErrorOf(std::string(kBase) + "seeds: [1]\nsweep:\n  duration_s: 3\n"),
              HasSubstr("sweep.duration_s: expected a non-empty list of values"));
  EXPECT_THAT(ErrorOf("name: s\nscenarios: [scenarios/no_such.yaml]\nseeds: [1]\n"),
              HasSubstr("cannot open the scenario file"));
}

}  // namespace
}  // namespace dve
