#pragma once

#include <string>
#include <vector>

#include "sim/loop/loop_summary.h"
#include "sim/scenario/scenario_config.h"

namespace dve {

/// One pass criterion of a scenario, checked against a run.
struct CriterionResult {
  std::string name;      ///< the key in pass_criteria
  std::string measured;  ///< what the run gave, with unit
  std::string limit;     ///< what the scenario allows, with unit
  bool passed = false;
};

/// The criteria the scenario sets (bounds of 0 and `false` flags are not checked).
std::vector<CriterionResult> CheckPassCriteria(const Scenario& scenario,
                                               const LoopSummary& summary);

}  // namespace dve
