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

/// Reads a scenario from YAML text without validating values (for round-trip tools and tests).
/// The estimator's assumed sensor keys the text leaves out take the sensors' values
/// (assumed_sensors.h).
/// `file_label` names the source in messages. Throws ScenarioError on malformed YAML, unknown
/// or duplicate keys and wrong types.
Scenario ParseScenarioYaml(const std::string& text, const std::string& file_label);

/// Parses and validates. Throws ScenarioError, naming the line of the offending key.
Scenario LoadScenarioYaml(const std::string& text, const std::string& file_label);

/// Reads, parses and validates a scenario file.
Scenario LoadScenarioFile(const std::string& path);

/// The resolved scenario (every default filled in) as YAML; loading it gives an equal scenario.
std::string ScenarioToYaml(const Scenario& scenario);

}  // namespace dve
