#pragma once

#include <string>

#include "sim/scenario/scenario_yaml.h"

namespace dve::testing {

/// What loading `text` as a scenario (named `file_label` in messages) reports, or
/// "(no error)" when it loads.
inline std::string ScenarioLoadError(const std::string& text,
                                     const std::string& file_label = "bad.yaml") {
  try {
    LoadScenarioYaml(text, file_label);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace dve::testing
