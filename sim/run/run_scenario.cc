#include "sim/run/run_scenario.h"

#include <opencv2/core.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "sim/loop/pass_criteria.h"
#include "sim/loop/wall_time.h"
#include "sim/mapping/run_maps.h"
#include "sim/output/atomic_file.h"
#include "sim/run/run_output.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/world/room_generator.h"

namespace dve {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The outcome: an early stop names itself; a run that reached its duration passes or not.
RunOutcome OutcomeOf(const LoopSummary& s, const std::vector<CriterionResult>& criteria) {
  switch (s.stop) {
    case EarlyStop::kDiverged: return RunOutcome::kDiverged;
    case EarlyStop::kLost: return RunOutcome::kLost;
    case EarlyStop::kCrashed: return RunOutcome::kCrashed;
    case EarlyStop::kNone: break;
  }
  for (const CriterionResult& c : criteria) {
    if (!c.passed) return RunOutcome::kCriteriaMissed;
  }
  return RunOutcome::kPass;
}

std::string MissedCriteria(const std::vector<CriterionResult>& criteria) {
  std::string missed;
  for (const CriterionResult& c : criteria) {
    if (!c.passed) missed += (missed.empty() ? "" : ", ") + c.name + " " + c.measured;
  }
  return missed;
}

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("RunScenario: no run directory");
  cv::setNumThreads(1);  // determinism: no OpenCV worker threads in a run
  RunRecorder recorder(options.out_dir);
  const std::unique_ptr<ClosedLoop> loop =
      ClosedLoop::ForScenario(WithGeneratedRoom(scenario, options.out_dir), &recorder);
  recorder.WriteText("scenario.yaml", ScenarioToYaml(AsRecorded(loop->scenario(), scenario)));
  if (options.on_start) options.on_start(*loop);
  if (options.frame_observer) loop->ObserveFrames(options.frame_observer);
  std::unique_ptr<mapping::RunMaps> maps;
  if (scenario.mapping.enabled && loop->estimator() != nullptr) {
    maps = std::make_unique<mapping::RunMaps>(scenario.mapping);
    loop->ObserveDepth([&maps](const DepthObservation& o) {
      // A diverged estimator has stopped: its frozen pose says nothing about the map.
      if (o.estimate_diverged) return;
      maps->Insert(o.depth_m, o.true_depth_m, o.intrinsics, o.X_WC_estimate, o.X_WC_true);
    });
  }

  const auto start = WallClock::now();
  const TimeNs end_ns = SecondsToNs(scenario.duration_s);
  TimeNs next_progress_ns = kNsPerSecond;
  while (loop->now_ns() < end_ns && !loop->stopped()) {
    loop->Step();
    if (options.on_progress && loop->now_ns() >= next_progress_ns) {
      options.on_progress({ToSeconds(loop->now_ns()), scenario.duration_s, SecondsSince(start)});
      next_progress_ns += kNsPerSecond;
    }
  }
  RunResult result;
  RunDiagnostics& d = result.diagnostics;
  d.wall_s = SecondsSince(start);
  if (options.on_progress) {
    options.on_progress({ToSeconds(loop->now_ns()), scenario.duration_s, d.wall_s});
  }
  d.summary = loop->summary();
  d.timing = loop->timing();
  const LoopSummary& s = d.summary;
  recorder.WriteReport(scenario.name, scenario.seed, loop->variant(), s);
  recorder.Flush();

  // The estimate, scored against the truth up to where the run ended.
  std::optional<RunScore> score;
  if (loop->estimator() != nullptr) {
    try {
      score = ScoreRun(options.out_dir);
    } catch (const std::invalid_argument&) {
      // Fewer than 3 poses: the run stopped at once. Estimator criteria then fail ("no
      // estimate") and the metrics stay NaN.
    }
    for (const FrameRecord& f : loop->frames()) {
      d.audited_feature_frames += f.audit.audited;
      d.off_feature_frames += f.audit.off;
    }
  }
  // The maps, scored along the same estimate.
  std::optional<mapping::ScoredMaps> scored_maps;
  if (maps && score) {
    d.map_fuse_s = maps->insert_wall_s();
    auto map_start = WallClock::now();
    scored_maps = maps->Score();
    d.map_score_s = SecondsSince(map_start);
    map_start = WallClock::now();
    maps->Write(*scored_maps, options.out_dir);
    d.map_write_s = SecondsSince(map_start);
    d.has_map = true;
    d.map = scored_maps->comparison.metrics;
    score->criteria.has_map = d.map.accuracy.count > 0;  // an empty map has nothing to pass
    score->criteria.map_accuracy_p90_m = d.map.accuracy.p90_m;
  }
  result.criteria = CheckPassCriteria(scenario, s, score ? &score->criteria : nullptr);

  result.scenario = scenario.name;
  result.seed = scenario.seed;
  result.variant = loop->variant();
  result.overrides = options.overrides;
  result.outcome = OutcomeOf(s, result.criteria);
  result.end_t_s = s.simulated_s;
  result.reason = s.stop != EarlyStop::kNone ? s.stop_reason : MissedCriteria(result.criteria);
  result.duration_s = scenario.duration_s;
  const bool flight = loop->flies();
  d.flies = flight;
  RunMetrics& m = result.metrics;
  m.tracking_rms_m = flight ? s.tracking_rms_m : kNaN;
  m.distance_travelled_m = s.path_length_m;
  m.ate_rmse_m = m.ate_unaligned_rmse_m = m.final_drift_percent = kNaN;
  m.max_position_error_m = m.track_audit_off_share = kNaN;
  m.map_accuracy_p90_m = m.map_completeness_p90_m = kNaN;
  if (d.has_map) {
    m.map_accuracy_p90_m = d.map.accuracy.p90_m;  // infinite (null) for an empty map
    m.map_completeness_p90_m = d.map.completeness.p90_m;
  }
  if (loop->estimator() != nullptr) {
    m.max_position_error_m = s.max_position_error_m;
    if (d.audited_feature_frames > 0) {
      m.track_audit_off_share =
          static_cast<double>(d.off_feature_frames) / d.audited_feature_frames;
    }
  }
  if (score) {
    d.has_estimate = true;
    d.ate_rmse_m = m.ate_rmse_m = score->posyaw.ate.translation_m.rmse;
    d.ate_unaligned_rmse_m = m.ate_unaligned_rmse_m = score->none.ate.translation_m.rmse;
    d.final_drift_percent = m.final_drift_percent = score->posyaw.drift.final_error_percent;
    WriteRunOutput(*loop, *score, result, options.out_dir,
                   scored_maps ? &*scored_maps : nullptr);
  }
  WriteFileAtomically(options.out_dir + "/result.json", RunResultToJson(result));
  return result;
}

}  // namespace dve
