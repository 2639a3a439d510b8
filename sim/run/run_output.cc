#include "sim/run/run_output.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sim/eval/association.h"
#include "sim/eval/figures.h"
#include "sim/eval/gnuplot.h"
#include "sim/eval/html_report.h"
#include "sim/eval/trajectory.h"
#include "sim/output/atomic_file.h"

namespace dve {
namespace {

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

eval::Score ScoreWith(const eval::Trajectory& gt, const eval::Trajectory& est,
                      eval::Alignment alignment) {
  eval::ScoreOptions options;
  options.alignment = alignment;
  return eval::ScoreTrajectories(gt, est, options);
}

// Tracked features per frame by modality (used in the update) and detections in total.
void DrawFeatures(const std::vector<FrameRecord>& frames, const std::string& png) {
  eval::PlotSeries used[3] = {{"used visual", {}, {}}, {"used depth", {}, {}},
                              {"used multimodal", {}, {}}};
  eval::PlotSeries detected{"detected (all)", {}, {}};
  for (const FrameRecord& f : frames) {
    const double t = ToSeconds(f.update.frame.t);
    for (int m = 0; m < 3; ++m) {
      used[m].x.push_back(t);
      used[m].y.push_back(f.update.frame.used.counts[m]);
    }
    detected.x.push_back(t);
    detected.y.push_back(f.update.frame.detected.Total());
  }
  eval::PlotPanel panel{"Features per frame by modality", "t [s]", "features",
                        {used[0], used[1], used[2], detected}};
  eval::RenderPng({panel}, png, 900, 450);
}

// Mean grey of what the estimator saw and of the render, along the run.
void DrawLight(const std::vector<FrameRecord>& frames, const std::string& png) {
  eval::PlotSeries seen{"camera output (estimator input)", {}, {}};
  eval::PlotSeries render{"render (scene light)", {}, {}};
  for (const FrameRecord& f : frames) {
    const double t = ToSeconds(f.update.frame.t);
    seen.x.push_back(t);
    seen.y.push_back(f.mean_grey);
    render.x.push_back(t);
    render.y.push_back(f.render_mean_grey);
  }
  eval::PlotPanel panel{"Light level along the path", "t [s]", "mean grey [8-bit DN]",
                        {seen, render}};
  eval::RenderPng({panel}, png, 900, 450);
}

nlohmann::ordered_json DistancesJson(const mapping::DistanceStatistics& d) {
  // Infinite distances (nothing to compare with) become null.
  const auto finite = [](double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
  };
  return {{"count", d.count},
          {"mean_m", finite(d.mean_m)},
          {"median_m", finite(d.median_m)},
          {"p90_m", finite(d.p90_m)},
          {"max_m", finite(d.max_m)},
          {"within_2_voxels", d.within_2_voxels}};
}

nlohmann::ordered_json MapJson(const mapping::MapMetrics& m) {
  return {{"voxel_m", m.voxel_m},
          {"estimate_voxels", m.estimate_voxels},
          {"reference_voxels", m.reference_voxels},
          {"accuracy", DistancesJson(m.accuracy)},
          {"completeness", DistancesJson(m.completeness)}};
}

}  // namespace

RunScore ScoreRun(const std::string& run_dir) {
  RunScore score;
  score.truth = eval::ReadTrajectory(run_dir + "/truth.tum", eval::TrajectoryFormat::kTum);
  score.estimate =
      eval::ReadTrajectory(run_dir + "/estimate.tum", eval::TrajectoryFormat::kTum);
  score.posyaw = ScoreWith(score.truth, score.estimate, eval::Alignment::kPosYaw);
  score.none = ScoreWith(score.truth, score.estimate, eval::Alignment::kNone);
  score.criteria.ate_rmse_m = score.posyaw.ate.translation_m.rmse;
  score.criteria.final_drift_percent = score.posyaw.drift.final_error_percent;
  return score;
}

void WriteRunOutput(const ClosedLoop& loop, const RunScore& score, const RunResult& result,
                    const std::string& run_dir, const mapping::ScoredMaps* maps) {
  WriteRunOutput(RunOutputSource{loop.scenario(), loop.variant(), loop.summary(), loop.flies(),
                                 loop.frames()},
                 score, result, run_dir, maps);
}

void WriteRunOutput(const RunOutputSource& run, const RunScore& score, const RunResult& result,
                    const std::string& run_dir, const mapping::ScoredMaps* maps) {
  const Scenario& scenario = run.scenario;
  const std::vector<CriterionResult>& criteria = result.criteria;
  const LoopSummary& s = run.summary;
  nlohmann::ordered_json metrics;
  metrics["scenario"] = scenario.name;
  metrics["seed"] = scenario.seed;
  metrics["variant"] = run.variant;
  metrics["outcome"] = OutcomeName(result.outcome);
  metrics["outcome_reason"] = result.reason;
  metrics["end_t_s"] = result.end_t_s;
  metrics["ate_posyaw_rmse_m"] = score.posyaw.ate.translation_m.rmse;
  metrics["ate_posyaw_rotation_rmse_deg"] = score.posyaw.ate.rotation_deg.rmse;
  metrics["ate_none_rmse_m"] = score.none.ate.translation_m.rmse;
  metrics["final_drift_percent"] = score.posyaw.drift.final_error_percent;
  metrics["final_drift_m"] = score.posyaw.drift.final_error_m;
  metrics["distance_travelled_m"] = score.posyaw.drift.distance_travelled_m;
  if (run.flies) {
    metrics["tracking_rms_m"] = s.tracking_rms_m;
    metrics["tracking_max_m"] = s.tracking_max_m;
  }
  metrics["diverged"] = s.diverged;
  metrics["divergence_t_s"] = s.divergence_t_s;
  metrics["divergence_reason"] = s.divergence_reason;
  metrics["camera_frames"] = s.camera_frames;
  metrics["posyaw"] = nlohmann::ordered_json::parse(eval::ScoreToJson(score.posyaw));
  if (maps) metrics["map"] = MapJson(maps->comparison.metrics);
  nlohmann::ordered_json pass = nlohmann::ordered_json::array();
  for (const CriterionResult& c : criteria) {
    pass.push_back({{"name", c.name}, {"measured", c.measured}, {"limit", c.limit},
                    {"passed", c.passed}});
  }
  metrics["pass_criteria"] = pass;
  WriteFileAtomically(run_dir + "/metrics.json", metrics.dump(2) + "\n");

  const eval::Trajectory& gt = score.truth;
  const eval::Trajectory& est = score.estimate;
  const eval::MatchedTrajectories matched =
      eval::Match(gt, est, eval::Associate(gt, est, score.posyaw.options.max_difference_s, 0.0));
  eval::DrawTopView(matched, score.posyaw.ate.transform, run_dir + "/top_view.png");
  eval::DrawAxisErrors(score.posyaw.ate, run_dir + "/axis_error.png");
  DrawFeatures(run.frames, run_dir + "/features.png");
  DrawLight(run.frames, run_dir + "/light.png");

  eval::HtmlReport report;
  report.title = "Run " + scenario.name;
  report.facts = {"scenario: " + scenario.name + ", seed " + std::to_string(scenario.seed) +
                      ", " + Fixed(s.simulated_s, 1) + " s simulated",
                  "variant: " + run.variant + ", " + std::to_string(s.camera_frames) +
                      " camera frames, gamma " +
                      Fixed(scenario.estimator.features.selection.gamma, 2),
                  "alignment: posyaw (4-DoF), " + std::to_string(score.posyaw.pairs) + " pairs"};
  report.metrics = {
      {"ATE RMSE (posyaw) [m]", Fixed(score.posyaw.ate.translation_m.rmse, 4), "", true},
      {"ATE RMSE (no alignment) [m]", Fixed(score.none.ate.translation_m.rmse, 4), "", true},
      {"final drift [% of distance]", Fixed(score.posyaw.drift.final_error_percent, 3), "",
       true},
      {"diverged", s.diverged ? "yes, at " + Fixed(s.divergence_t_s, 2) + " s" : "no", "",
       true},
      {"outcome", std::string(OutcomeName(result.outcome)) +
                      (result.reason.empty() ? "" : " (" + result.reason + ")"),
       "", result.passed()}};
  if (run.flies) {
    report.metrics.push_back({"tracking RMS [m]", Fixed(s.tracking_rms_m, 4), "", true});
  }
  if (maps) {
    const mapping::MapMetrics& m = maps->comparison.metrics;
    report.metrics.push_back({"map accuracy median / p90 [m]",
                              Fixed(m.accuracy.median_m, 4) + " / " + Fixed(m.accuracy.p90_m, 4),
                              "", true});
    report.metrics.push_back({"map completeness median / p90 [m]",
                              Fixed(m.completeness.median_m, 4) + " / " +
                                  Fixed(m.completeness.p90_m, 4),
                              "", true});
  }
  for (const CriterionResult& c : criteria) {
    report.metrics.push_back({"criterion " + c.name, c.measured, c.limit, c.passed});
  }
  report.figures = {{"top_view.png", "Top view: truth and posyaw-aligned estimate (Fig. 5)"},
                    {"axis_error.png", "Position error per axis over time (Fig. 6)"},
                    {"features.png", "Features used per frame by modality"},
                    {"light.png", "Light level along the path"}};
  if (maps) {
    report.figures.push_back(
        {"map_estimate.png", "Estimated map: top and oblique views by height and by error "
                             "(map_estimate.ply / .bt; reference: map_reference.*)"});
  }
  WriteFileAtomically(run_dir + "/report.html", eval::RenderHtmlReport(report));
}

}  // namespace dve
