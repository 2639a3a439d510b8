#pragma once

#include <string>

namespace dve {

/// How a run ended (README "Run outcomes"). A run that stops early is scored up to that moment.
enum class RunOutcome {
  kPass,            ///< ran to its duration and met every pass criterion
  kCriteriaMissed,  ///< ran to its duration and missed at least one criterion
  kDiverged,        ///< the estimator declared divergence (its own report: time and reason)
  kLost,            ///< the estimate strayed beyond outcome.lost_error_m from the truth
  kCrashed,         ///< the vehicle touched the world's geometry (time and geom)
  kTimeout,         ///< killed after the study's run_timeout_s (set by the study runner)
  kError,           ///< the run's process failed: its exit code or signal (study runner)
};

/// The outcome's name in result.json and study tables: pass, criteria_missed, diverged, lost,
/// crashed, timeout, error.
const char* OutcomeName(RunOutcome outcome);
/// The outcome of a name; throws std::invalid_argument for an unknown one.
RunOutcome OutcomeFromName(const std::string& name);
/// Every outcome, in the order above.
constexpr RunOutcome kAllOutcomes[] = {RunOutcome::kPass,     RunOutcome::kCriteriaMissed,
                                       RunOutcome::kDiverged, RunOutcome::kLost,
                                       RunOutcome::kCrashed,  RunOutcome::kTimeout,
                                       RunOutcome::kError};

}  // namespace dve
