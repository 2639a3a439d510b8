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

/// How the estimate of an estimator-fed run scored against the truth (sim/eval).
struct EstimateScore {
  double ate_rmse_m = 0.0;            ///< posyaw-aligned ATE RMSE [m]
  double final_drift_percent = 0.0;   ///< posyaw-aligned final error / distance [%]
  bool has_map = false;               ///< the run built a non-empty map and scored it
  double map_accuracy_p90_m = 0.0;    ///< estimated map -> reference map, 90th percentile [m]
};

/// The criteria the scenario sets (bounds of 0 and `false` flags are not checked). Estimator
/// criteria fail when `estimate` is null (the run had no estimate to score).
std::vector<CriterionResult> CheckPassCriteria(const Scenario& scenario,
                                               const LoopSummary& summary,
                                               const EstimateScore* estimate = nullptr);

}  // namespace dve
