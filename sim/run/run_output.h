#pragma once

#include <string>
#include <vector>

#include "sim/eval/score.h"
#include "sim/loop/closed_loop.h"
#include "sim/loop/pass_criteria.h"
#include "sim/run/run_result.h"
#include "sim/mapping/run_maps.h"

namespace dve {

/// The estimate of a finished estimator run scored against its truth, as both lie in the run
/// directory (truth.tum, estimate.tum; same timestamps, so association is exact).
struct RunScore {
  eval::Trajectory truth;     ///< truth.tum, as read
  eval::Trajectory estimate;  ///< estimate.tum, as read
  eval::Score posyaw;  ///< posyaw (4-DoF) alignment, as rpg for visual-inertial estimates
  eval::Score none;    ///< no alignment: estimator W = plant W at the start
  EstimateScore criteria;  ///< what the pass criteria read (posyaw)
};

/// Reads the run's trajectories and scores them. Throws std::invalid_argument when fewer
/// than 3 poses match.
RunScore ScoreRun(const std::string& run_dir);

/// What a run's output describes: the closed loop's, or a replay's (sim/dataset/replay.h).
struct RunOutputSource {
  const Scenario& scenario;               ///< the configuration that ran
  const std::string& variant;             ///< the loop's variant, or "replay"
  const LoopSummary& summary;
  bool flies;                             ///< a flown vehicle (tracking error is reported)
  const std::vector<FrameRecord>& frames; ///< every camera frame
};

/// Writes metrics.json, top_view.png, axis_error.png, features.png, light.png and
/// report.html into the run directory: the score, the outcome and the criteria of `result`;
/// with `maps` (written by RunMaps::Write) also their metrics ("map" in metrics.json) and figure.
void WriteRunOutput(const RunOutputSource& run, const RunScore& score, const RunResult& result,
                    const std::string& run_dir, const mapping::ScoredMaps* maps = nullptr);
/// The same for a closed loop that has run.
void WriteRunOutput(const ClosedLoop& loop, const RunScore& score, const RunResult& result,
                    const std::string& run_dir, const mapping::ScoredMaps* maps = nullptr);

}  // namespace dve
