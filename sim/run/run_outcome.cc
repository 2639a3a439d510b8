#include "sim/run/run_outcome.h"

#include <stdexcept>

namespace dve {

const char* OutcomeName(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kPass: return "pass";
    case RunOutcome::kCriteriaMissed: return "criteria_missed";
    case RunOutcome::kDiverged: return "diverged";
    case RunOutcome::kLost: return "lost";
    case RunOutcome::kCrashed: return "crashed";
    case RunOutcome::kTimeout: return "timeout";
    case RunOutcome::kError: return "error";
  }
  return "error";
}

RunOutcome OutcomeFromName(const std::string& name) {
  for (RunOutcome outcome : kAllOutcomes) {
    if (name == OutcomeName(outcome)) return outcome;
  }
  throw std::invalid_argument("unknown run outcome '" + name + "'");
}

}  // namespace dve
