#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/loop/closed_loop.h"
#include "sim/loop/pass_criteria.h"
#include "sim/mapping/map_error.h"
#include "sim/run/run_outcome.h"

namespace dve {

/// The scores of a run that a study aggregates. A value that the run has no way to give (no
/// estimate in a truth-fed flight, no reference for a hand-held path) is NaN, "null" in JSON.
struct RunMetrics {
  double ate_rmse_m = 0.0;             ///< posyaw-aligned ATE RMSE of the estimate [m]
  double ate_unaligned_rmse_m = 0.0;   ///< ATE RMSE without alignment [m]
  double final_drift_percent = 0.0;    ///< posyaw-aligned final error / distance [%]
  double tracking_rms_m = 0.0;         ///< RMS of |p_WB - p_ref| (flights) [m]
  double max_position_error_m = 0.0;   ///< largest |p_WB estimate - p_WB true| [m]
  double distance_travelled_m = 0.0;   ///< true path length [m]
  double track_audit_off_share = 0.0;  ///< tracked feature-frames more than 3 px off [0, 1]
  double map_accuracy_p90_m = 0.0;      ///< estimated map to the reference, 90th percentile [m]
  double map_completeness_p90_m = 0.0;  ///< reference map to the estimated, 90th percentile [m]
};

/// What a run measured of itself that differs between equal runs, or is too bulky for the
/// result file: kept in memory only, for `dve run`'s printout.
struct RunDiagnostics {
  LoopSummary summary;
  LoopTiming timing;    ///< wall time by part [s]
  double wall_s = 0.0;  ///< wall time of the stepping [s]
  long audited_feature_frames = 0;  ///< track audit: tracked feature-frames checked
  long off_feature_frames = 0;      ///< ... of which more than 3 px off
  bool flies = false;               ///< a flight, not a path carried by hand
  bool has_estimate = false;        ///< the run had an estimator, and its estimate was scored
  double ate_rmse_m = 0.0, ate_unaligned_rmse_m = 0.0, final_drift_percent = 0.0;
  // The run's maps (scenario key `mapping`), when it built them.
  bool has_map = false;
  mapping::MapMetrics map;
  double map_fuse_s = 0.0;   ///< wall time fusing depth during the run [s]
  double map_score_s = 0.0;  ///< wall time scoring the maps after it [s]
  double map_write_s = 0.0;  ///< wall time writing the map files and figure [s]
  double frame_load_s = 0.0; ///< a replay's wall time reading and decoding its frames [s]
};

/// What one run gave: computed in memory by RunScenario and written as result.json (schema
/// "dve.run_result", version kRunResultVersion). Holds nothing that differs between equal runs
/// (no wall time, no paths), so equal runs give byte-identical result files.
struct RunResult {
  std::string scenario;  ///< the scenario's name
  std::uint64_t seed = 0;
  std::string variant;   ///< the loop variant (ClosedLoop::variant)
  /// Keys set from outside the scenario file ("key=value", in the order applied).
  std::vector<std::string> overrides;
  RunOutcome outcome = RunOutcome::kError;
  double end_t_s = 0.0;      ///< simulated time at which the run ended [s]
  std::string reason;        ///< why it ended so, for people ("" for pass)
  double duration_s = 0.0;   ///< the scenario's duration [s]
  RunMetrics metrics;
  std::vector<CriterionResult> criteria;
  RunDiagnostics diagnostics;  ///< not in result.json

  bool passed() const { return outcome == RunOutcome::kPass; }
};

constexpr int kRunResultVersion = 1;

/// result.json's text: two-space indented JSON ending in a newline.
std::string RunResultToJson(const RunResult& result);
/// Reads result.json's text; throws std::invalid_argument naming `label` when it is not a
/// run result of this version (a truncated file, another schema).
RunResult RunResultFromJson(const std::string& text, const std::string& label);

}  // namespace dve
