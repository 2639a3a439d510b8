// Fuzz target of the strict study loader: any text either loads (every cell's scenario loaded
// with its overrides) or is refused with a ScenarioError naming file, line and key. Any other
// exception, a crash, a hang or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario/study_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    dve::LoadStudyYaml(text, "fuzz_study.yaml");
  } catch (const dve::ScenarioError&) {
  }
  return 0;
}
