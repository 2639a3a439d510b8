// The benchmark set file: the shipped set loads with the sequences the issue asks for, and a
// bad set file is refused with its line and key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include "sim/scenario/benchmark_config.h"
#include "sim/scenario/world_config.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

TEST(BenchmarkYamlTest, TheShippedSetHoldsEverySequenceOfTheIssue) {
  const BenchmarkSetConfig set =
      LoadBenchmarkSetFile(ResolveRepositoryPath("scenarios/benchmarks/dark_rooms.yaml"));
  EXPECT_EQ(set.name, "dve_dark_rooms");
  std::map<std::string, int> per_scenario;
  for (const BenchmarkSequence& s : set.sequences) ++per_scenario[s.scenario];
  // lit, dim, dark, fast hand-held in the paper's room; three rectangle flights; the
  // textureless room and ten rooms at two light levels from the generator.
  EXPECT_EQ(per_scenario["scenarios/benchmarks/dark_room_walk.yaml"], 4);
  EXPECT_EQ(per_scenario["scenarios/benchmarks/rectangle_flight.yaml"], 3);
  EXPECT_EQ(per_scenario["scenarios/benchmarks/procedural_room_walk.yaml"], 21);
  ASSERT_EQ(set.sequences.size(), 28u);
  EXPECT_EQ(set.sequences[0].name, "lit");
  EXPECT_EQ(set.sequences[3].name, "dark_textureless");
  EXPECT_EQ(set.sequences.back().name, "room10_dark");
  for (const BenchmarkSequence& s : set.sequences) {
    const Scenario scenario = LoadScenarioFile(ResolveRepositoryPath(s.scenario), s.set);
    // A benchmark's motion must not depend on the estimator under test.
    EXPECT_EQ(scenario.control.feedback, "truth") << s.name;
    EXPECT_FALSE(s.description.empty()) << s.name;
  }
}

std::string ErrorOf(const std::string& yaml) {
  try {
    LoadBenchmarkSetYaml(yaml, "set.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(BenchmarkYamlTest, BadSetFilesNameTheirLineAndKey) {
  const std::string walk = "scenarios/benchmarks/dark_room_walk.yaml";
  EXPECT_THAT(ErrorOf("name: a\nsequence: []\n"),
              HasSubstr("set.yaml:2: sequence: unknown key (did you mean 'sequences'?)"));
  EXPECT_THAT(ErrorOf("name: a\n"), HasSubstr("sequences: missing"));
  EXPECT_THAT(ErrorOf("name: A b\nsequences: [{name: x, scenario: " + walk + "}]\n"),
              HasSubstr("set.yaml:1: name: may hold only a-z, 0-9 and '_'"));
  EXPECT_THAT(ErrorOf("name: a\nsequences:\n  - {name: x, scenario: " + walk +
                      "}\n  - {name: x, scenario: " + walk + "}\n"),
              HasSubstr("set.yaml:4: sequences[1].name: 'x' is listed twice"));
  EXPECT_THAT(ErrorOf("name: a\nsequences:\n  - {name: x}\n"),
              HasSubstr("set.yaml:3: sequences[0].scenario: missing"));
  EXPECT_THAT(ErrorOf("name: a\nsequences:\n  - {name: x, scenario: " + walk +
                      ", sett: {}}\n"),
              HasSubstr("sequences[0].sett: unknown key (did you mean 'set'?)"));
  // A sequence's keys are checked by the scenario loader, before anything runs.
  EXPECT_THAT(ErrorOf("name: a\nsequences:\n  - name: x\n    scenario: " + walk +
                      "\n    set: {world.lighting.light_scael: 0.1}\n"),
              HasSubstr("set.yaml:3: sequences[0] (x):"));
  EXPECT_THAT(ErrorOf("name: a\nsequences:\n  - name: x\n    scenario: " + walk +
                      "\n    set: {world.lighting.light_scael: 0.1}\n"),
              HasSubstr("light_scael"));
  EXPECT_THAT(ErrorOf("name: a\nsequences: [{name: x, scenario: no/such.yaml}]\n"),
              HasSubstr("sequences[0] (x):"));
  EXPECT_THAT(ErrorOf("name: [a\n"), HasSubstr("malformed YAML"));
}

}  // namespace
}  // namespace dve
