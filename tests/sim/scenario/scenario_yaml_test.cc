#include "sim/scenario/scenario_yaml.h"
#include "tests/test_utilities/scenario_errors.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "sim/scenario/yaml_archive.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

/// Changes every field a struct serialises to a value unlike its default, so a round trip that
/// dropped or mixed up a field shows up as a difference.
class PerturbArchive {
 public:
  template <class T>
  void Field(const char* /*key*/, T& value) {
    Perturb(value);
  }

 private:
  template <class T>
  void Perturb(T& value) {
    ++counter_;
    if constexpr (yaml::IsConfigStruct<T>::value) {
      value.Serialize(*this);
    } else if constexpr (yaml::IsVector<T>::value) {
      value.emplace_back();
      for (auto& item : value) Perturb(item);
    } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      value += Eigen::Vector3d(0.25, -0.5, 1.0 / 3.0) * counter_;
    } else if constexpr (std::is_same_v<T, bool>) {
      value = !value;
    } else if constexpr (std::is_same_v<T, std::string>) {
      value += "_perturbed" + std::to_string(counter_);
    } else if constexpr (std::is_floating_point_v<T>) {
      value = value * 1.7 + 0.1 / counter_;
    } else {
      value += static_cast<T>(counter_);
    }
  }
  int counter_ = 0;
};

TEST(ScenarioYamlTest, DefaultScenarioRoundTrips) {
  const std::string text = ScenarioToYaml(Scenario{});
  EXPECT_EQ(ScenarioToYaml(LoadScenarioYaml(text, "default.yaml")), text);
}

// Every config struct is reached from Scenario, so perturbing all of Scenario's fields checks
// the load/write round trip of each of them.
TEST(ScenarioYamlTest, EveryFieldOfEveryStructRoundTrips) {
  Scenario perturbed;
  PerturbArchive perturb;
  perturbed.Serialize(perturb);
  const std::string text = ScenarioToYaml(perturbed);
  EXPECT_NE(text, ScenarioToYaml(Scenario{}));
  EXPECT_EQ(ScenarioToYaml(ParseScenarioYaml(text, "perturbed.yaml")), text);
}

TEST(ScenarioYamlTest, AbsentKeysKeepTheirDefaults) {
  const Scenario s = LoadScenarioYaml("name: hover\nsensors:\n  imu:\n    gyro_noise_density: 1e-4\n",
                                      "partial.yaml");
  EXPECT_EQ(s.name, "hover");
  EXPECT_DOUBLE_EQ(s.sensors.imu.gyro_noise_density, 1e-4);
  EXPECT_DOUBLE_EQ(s.sensors.imu.accel_noise_density, ImuConfig{}.accel_noise_density);
  EXPECT_DOUBLE_EQ(s.rates.imu_hz, 200.0);
}

using testing::ScenarioLoadError;

TEST(ScenarioYamlTest, MisspeltKeyNamesFileLineAndPathWithASuggestion) {
  const std::string error =
      ScenarioLoadError("name: x\nsensors:\n  imu:\n    gyro_noise_denisty: 1e-4\n");
  EXPECT_THAT(error, HasSubstr("bad.yaml:4: sensors.imu.gyro_noise_denisty: unknown key "
                               "(did you mean 'gyro_noise_density'?)"));
}

TEST(ScenarioYamlTest, EveryParseProblemIsReportedInDocumentOrder) {
  const std::string error = ScenarioLoadError("zzz: 1\nname: x\nduration_s: ten\naaa: 2\n");
  EXPECT_THAT(error, HasSubstr("bad.yaml:1: zzz: unknown key\nbad.yaml:3: duration_s: expected a "
                               "number, got 'ten'\nbad.yaml:4: aaa: unknown key"));
}

TEST(ScenarioYamlTest, WrongTypesNameTheExpectedType) {
  EXPECT_THAT(ScenarioLoadError("rates: 5\n"), HasSubstr("bad.yaml:1: rates: expected a mapping, got a scalar"));
  EXPECT_THAT(ScenarioLoadError("seed: -3\n"),
              HasSubstr("bad.yaml:1: seed: expected a non-negative whole number (64-bit), got '-3'"));
  EXPECT_THAT(ScenarioLoadError("seed: 1.5\n"), HasSubstr("seed: expected a non-negative whole number"));
  EXPECT_THAT(ScenarioLoadError("seed: 99999999999999999999999\n"), HasSubstr("does not fit"));
  EXPECT_THAT(ScenarioLoadError("duration_s: \"10\"\n"),
              HasSubstr("duration_s: expected a number, got a quoted string"));
  EXPECT_THAT(ScenarioLoadError("duration_s:\n"), HasSubstr("duration_s: expected a number, got nothing"));
  EXPECT_THAT(ScenarioLoadError("duration_s: [1, 2]\n"), HasSubstr("expected a number, got a list"));
  EXPECT_THAT(ScenarioLoadError("duration_s: nan\n"), HasSubstr("expected a number, got 'nan'"));
  EXPECT_THAT(ScenarioLoadError("name: [a]\n"), HasSubstr("name: expected a string, got a list"));
}

TEST(ScenarioYamlTest, DuplicateKeysAreRejected) {
  EXPECT_THAT(ScenarioLoadError("name: a\nseed: 1\nname: b\n"),
              HasSubstr("bad.yaml:3: name: duplicate key (first given on line 1)"));
}

TEST(ScenarioYamlTest, MalformedYamlNamesTheLine) {
  EXPECT_THAT(ScenarioLoadError("name: x\nrates: {physics_hz: 1000\n"), HasSubstr("bad.yaml:"));
  EXPECT_THAT(ScenarioLoadError("name: x\nrates: {physics_hz: 1000\n"), HasSubstr("malformed YAML"));
  EXPECT_THAT(ScenarioLoadError("- 1\n- 2\n"), HasSubstr("bad.yaml:1: the scenario must be a YAML mapping"));
  EXPECT_THAT(ScenarioLoadError(""), HasSubstr("must be a YAML mapping of keys, got nothing"));
}

TEST(ScenarioYamlTest, MissingFileIsNamed) {
  EXPECT_THAT([] { LoadScenarioFile("no/such/scenario.yaml"); },
              ::testing::ThrowsMessage<ScenarioError>(
                  HasSubstr("no/such/scenario.yaml: cannot open the scenario file")));
}

// One case per message that Validate() can give: the YAML that triggers it and the expected
// "line: key.path: problem" text.
struct ValidationCase {
  const char* yaml;
  const char* expected;
};

class ScenarioValidationTest : public ::testing::TestWithParam<ValidationCase> {};

TEST_P(ScenarioValidationTest, MessageNamesLineKeyAndValue) {
  EXPECT_THAT(ScenarioLoadError(GetParam().yaml), HasSubstr(GetParam().expected));
}

INSTANTIATE_TEST_SUITE_P(
    EveryMessage, ScenarioValidationTest,
    ::testing::Values(
        ValidationCase{"name: \"\"\n", "bad.yaml:1: name: must not be empty"},
        ValidationCase{"name: Hover-1\n",
                       "bad.yaml:1: name: may hold only a-z, 0-9 and '_', got 'Hover-1'"},
        ValidationCase{"name: a\nduration_s: -5\n",
                       "bad.yaml:2: duration_s: must be in [0.001, 1e+06], got -5"},
        ValidationCase{"duration_s: .inf\n", "bad.yaml:1: duration_s: must be finite, got inf"},
        ValidationCase{"rates:\n  physics_hz: 0\n",
                       "bad.yaml:2: rates.physics_hz: must be in [0.01, 100000], got 0"},
        ValidationCase{"rates:\n  camera_hz: 7\n",
                       "bad.yaml:2: rates.camera_hz: period 1/7 s is not a whole number of "
                       "nanoseconds"},
        ValidationCase{"rates:\n  imu_hz: 400\n  physics_hz: 500\n",
                       "bad.yaml:2: rates.imu_hz: 400 Hz is not the physics rate 500 Hz divided "
                       "by a whole number"},
        ValidationCase{"sensors:\n  imu:\n    gyro_noise_density: -0.1\n",
                       "bad.yaml:3: sensors.imu.gyro_noise_density: must be >= 0, got -0.1"},
        ValidationCase{"sensors:\n  imu:\n    gyro_bias_random_walk: -1e-6\n",
                       "bad.yaml:3: sensors.imu.gyro_bias_random_walk: must be >= 0, got -1e-06"},
        ValidationCase{"sensors:\n  imu:\n    accel_noise_density: -2\n",
                       "bad.yaml:3: sensors.imu.accel_noise_density: must be >= 0, got -2"},
        ValidationCase{"sensors:\n  imu:\n    accel_bias_random_walk: .nan\n",
                       "bad.yaml:3: sensors.imu.accel_bias_random_walk: must be finite, got nan"},
        ValidationCase{"sensors:\n  camera_timing:\n    time_offset_s: 0.08\n"
                       "    timestamp_jitter_s: 0.03\n",
                       "bad.yaml:4: sensors.camera_timing.timestamp_jitter_s: time_offset_s + "
                       "timestamp_jitter_s must be below the camera period 1/10 s, got 0.11"},
        ValidationCase{"mapping:\n  voxel_m: 0\n",
                       "bad.yaml:2: mapping.voxel_m: must be in [0.005, 1], got 0"},
        ValidationCase{"mapping:\n  max_range_m: -6\n",
                       "bad.yaml:2: mapping.max_range_m: must be in [0.1, 100], got -6"},
        ValidationCase{"mapping:\n  frame_step: 0\n",
                       "bad.yaml:2: mapping.frame_step: must be in [1, 1000], got 0"},
        ValidationCase{"pass_criteria:\n  map_accuracy_p90_max_m: -1\n",
                       "bad.yaml:2: pass_criteria.map_accuracy_p90_max_m: must be >= 0, got -1"},
        ValidationCase{"mapping: {enabled: false}\npass_criteria:\n  map_accuracy_p90_max_m: 0.1\n",
                       "bad.yaml:3: pass_criteria.map_accuracy_p90_max_m: needs mapping.enabled: "
                       "true"}));

TEST(ScenarioYamlTest, ShippedScenariosLoad) {
  for (const char* path : {"scenarios/rectangle_flight_lowlight.yaml"}) {
    EXPECT_NO_THROW(LoadScenarioFile(path)) << path;
  }
}

}  // namespace
}  // namespace dve
