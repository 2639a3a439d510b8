// Fuzz target of the strict scenario loader: any text either loads or is refused with a
// ScenarioError (file, line, key path). Any other exception, a crash or a sanitizer report is a
// bug, and so is a loaded scenario whose resolved YAML does not load back to the same YAML.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sim/scenario/scenario_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dve::Scenario scenario;
  try {
    scenario = dve::LoadScenarioYaml(text, "fuzz.yaml");
  } catch (const dve::ScenarioError&) {
    return 0;
  }
  const std::string resolved = dve::ScenarioToYaml(scenario);
  if (dve::ScenarioToYaml(dve::LoadScenarioYaml(resolved, "resolved.yaml")) != resolved) {
    std::abort();
  }
  return 0;
}
