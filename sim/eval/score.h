#pragma once

#include <string>
#include <vector>

#include "sim/eval/metrics.h"

namespace dve::eval {

struct ScoreOptions {
  Alignment alignment = Alignment::kSe3;
  double max_difference_s = 0.02;  ///< association window [s] (TUM's default)
  double offset_s = 0.0;           ///< added to the estimate's timestamps [s]
  /// Sub-trajectory lengths for relative errors [m]; empty means rpg's 10-50 % of the
  /// ground-truth path length.
  std::vector<double> relative_lengths_m;
};

/// Everything `dve score` reports for one estimate against its ground truth.
struct Score {
  ScoreOptions options;
  std::size_t gt_poses = 0;
  std::size_t est_poses = 0;
  std::size_t pairs = 0;
  AbsoluteError ate;
  std::vector<RelativeError> relative;
  FinalDrift drift;
};

/// Associates, aligns and scores. Throws std::invalid_argument when fewer than 3 poses match
/// (the message gives both time ranges, the usual cause being different clocks).
Score ScoreTrajectories(const Trajectory& gt, const Trajectory& est, const ScoreOptions& options);

/// The score as a JSON document (metrics.json), without the per-axis series.
std::string ScoreToJson(const Score& score);

/// The score as a short human-readable table.
std::string FormatScore(const Score& score);

}  // namespace dve::eval
