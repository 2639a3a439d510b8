#include "sim/eval/score.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace dve::eval {
namespace {

nlohmann::ordered_json StatisticsJson(const ErrorStatistics& s) {
  return {{"count", s.count}, {"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median},
          {"std", s.std},     {"min", s.min},   {"max", s.max}};
}

std::string TimeRange(const Trajectory& trajectory) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.3f, %.3f] s", ToSeconds(trajectory.front().t),
                ToSeconds(trajectory.back().t));
  return text;
}

}  // namespace

Score ScoreTrajectories(const Trajectory& gt, const Trajectory& est,
                        const ScoreOptions& options) {
  Score score;
  score.options = options;
  score.gt_poses = gt.size();
  score.est_poses = est.size();
  const std::vector<AssociatedPair> pairs =
      Associate(gt, est, options.max_difference_s, options.offset_s);
  score.pairs = pairs.size();
  if (pairs.size() < 3) {
    throw std::invalid_argument(
        "only " + std::to_string(pairs.size()) + " poses match within " +
        std::to_string(options.max_difference_s) + " s: ground truth spans " + TimeRange(gt) +
        ", the estimate " + TimeRange(est));
  }
  const MatchedTrajectories matched = Match(gt, est, pairs);
  score.ate = ComputeAbsoluteError(matched, options.alignment);
  const std::vector<double> lengths = options.relative_lengths_m.empty()
                                          ? DefaultRelativeLengths(PathLength(gt))
                                          : options.relative_lengths_m;
  score.relative = ComputeRelativeErrors(matched, lengths, score.ate.transform.scale);
  score.drift = ComputeFinalDrift(matched, score.ate.transform);
  return score;
}

std::string ScoreToJson(const Score& score) {
  nlohmann::ordered_json relative = nlohmann::ordered_json::array();
  for (const RelativeError& r : score.relative) {
    relative.push_back({{"length_m", r.length_m},
                        {"translation_m", StatisticsJson(r.translation_m)},
                        {"translation_percent", StatisticsJson(r.translation_percent)},
                        {"rotation_deg", StatisticsJson(r.rotation_deg)},
                        {"yaw_deg", StatisticsJson(r.yaw_deg)},
                        {"gravity_deg", StatisticsJson(r.gravity_deg)}});
  }
  const SimilarityTransform& T = score.ate.transform;
  nlohmann::ordered_json json = {
      {"alignment", AlignmentName(score.options.alignment)},
      {"max_difference_s", score.options.max_difference_s},
      {"offset_s", score.options.offset_s},
      {"gt_poses", score.gt_poses},
      {"est_poses", score.est_poses},
      {"pairs", score.pairs},
      {"alignment_transform",
       {{"scale", T.scale},
        {"rotation", {T.R(0, 0), T.R(0, 1), T.R(0, 2), T.R(1, 0), T.R(1, 1), T.R(1, 2),
                      T.R(2, 0), T.R(2, 1), T.R(2, 2)}},
        {"translation_m", {T.t.x(), T.t.y(), T.t.z()}}}},
      {"ate_translation_m", StatisticsJson(score.ate.translation_m)},
      {"ate_rotation_deg", StatisticsJson(score.ate.rotation_deg)},
      {"relative_error", relative},
      {"final_drift",
       {{"distance_travelled_m", score.drift.distance_travelled_m},
        {"final_error_m", score.drift.final_error_m},
        {"final_error_percent", score.drift.final_error_percent}}}};
  return json.dump(2) + "\n";
}

std::string FormatScore(const Score& score) {
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line, "pairs %zu of %zu estimate poses (ground truth %zu), align %s\n",
                score.pairs, score.est_poses, score.gt_poses,
                AlignmentName(score.options.alignment));
  text += line;
  const ErrorStatistics& t = score.ate.translation_m;
  std::snprintf(line, sizeof line,
                "ATE translation [m]  rmse %.6f  mean %.6f  median %.6f  std %.6f  min %.6f  "
                "max %.6f\n",
                t.rmse, t.mean, t.median, t.std, t.min, t.max);
  text += line;
  const ErrorStatistics& r = score.ate.rotation_deg;
  std::snprintf(line, sizeof line, "ATE rotation [deg]   rmse %.4f  mean %.4f  max %.4f\n",
                r.rmse, r.mean, r.max);
  text += line;
  if (score.options.alignment == Alignment::kSim3) {
    std::snprintf(line, sizeof line, "sim3 scale %.6f\n", score.ate.transform.scale);
    text += line;
  }
  for (const RelativeError& e : score.relative) {
    std::snprintf(line, sizeof line,
                  "relative error over %.2f m (%zu segments): translation mean %.4f m "
                  "(%.3f %%), rotation mean %.4f deg, yaw mean %.4f deg\n",
                  e.length_m, e.translation_m.count, e.translation_m.mean,
                  e.translation_percent.mean, e.rotation_deg.mean, e.yaw_deg.mean);
    text += line;
  }
  std::snprintf(line, sizeof line,
                "final drift %.4f m over %.3f m travelled (%.3f %% of distance)\n",
                score.drift.final_error_m, score.drift.distance_travelled_m,
                score.drift.final_error_percent);
  text += line;
  return text;
}

}  // namespace dve::eval
