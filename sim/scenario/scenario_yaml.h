#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sim/scenario/scenario_config.h"

namespace dve {

/// A scenario file that cannot be used. what() lists every problem, one per line, each as
/// "file:line: key.path: problem".
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// One scenario key set from outside its file: `dve run --set`, a study's sweep.
struct ScenarioOverride {
  std::string key_path;    ///< dotted key path, e.g. world.lighting.light_scale
  std::string value_yaml;  ///< the value as YAML text, e.g. 0.3 or [1, 2]
};

/// Reads a scenario from YAML text without validating values (for round-trip tools and tests).
/// The estimator's assumed sensor keys the text leaves out take the sensors' values
/// (assumed_sensors.h).
/// `file_label` names the source in messages. Throws ScenarioError on malformed YAML, unknown
/// or duplicate keys and wrong types.
Scenario ParseScenarioYaml(const std::string& text, const std::string& file_label);

/// Parses and validates. Throws ScenarioError, naming the line of the offending key.
Scenario LoadScenarioYaml(const std::string& text, const std::string& file_label,
                          const std::vector<ScenarioOverride>& overrides = {});

/// Parses "key.path=value" (`dve run --set`). Throws ScenarioError when it is not of that form.
ScenarioOverride ParseScenarioOverride(const std::string& assignment);

/// Reads, parses and validates a scenario file. Each override replaces (or adds) its key before
/// the strict reading, so it is checked like the file's own keys; a path that names no scenario
/// key is an error that names the override.
Scenario LoadScenarioFile(const std::string& path,
                          const std::vector<ScenarioOverride>& overrides = {});

/// The resolved scenario (every default filled in) as YAML; loading it gives an equal scenario.
std::string ScenarioToYaml(const Scenario& scenario);

}  // namespace dve
