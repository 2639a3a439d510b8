#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "sim/output/atomic_file.h"
#include "sim/render/renderer.h"
#include "sim/run/run_scenario.h"
#include "sim/scenario/scenario_yaml.h"
#include "tools/dve/commands.h"
#include "tools/dve/progress_display.h"
#include "tools/dve/run_video.h"

namespace dve::cli {
namespace {

constexpr const char* kDefaultScenario = "scenarios/rectangle_flight_lowlight.yaml";

struct RunCommandOptions {
  std::string scenario = kDefaultScenario;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::vector<std::string> set;
  std::string out;
  bool video = false;
  bool quiet = false;
};

void PrintResult(const RunResult& result) {
  const RunDiagnostics& d = result.diagnostics;
  const LoopSummary& s = d.summary;
  std::printf("simulated %.3f s in %.3f s wall: %.2fx real time\n", s.simulated_s, d.wall_s,
              s.simulated_s / d.wall_s);
  const LoopTiming& t = d.timing;
  const double parts = t.physics_s + t.render_s + t.sensors_s + t.front_end_s + t.filter_s +
                       t.control_s + d.map_fuse_s;
  std::printf("time: render %.2f s, sensor models %.2f s, front end %.2f s, filter %.2f s, "
              "control %.2f s, physics %.2f s, mapping %.2f s, other %.2f s\n",
              t.render_s, t.sensors_s, t.front_end_s, t.filter_s, t.control_s, t.physics_s,
              d.map_fuse_s, d.wall_s - parts);
  if (d.flies) {
    std::printf("tracking error: %.4f m RMS, %.4f m max; max |roll| %.2f deg, |pitch| %.2f deg\n",
                s.tracking_rms_m, s.tracking_max_m, s.max_abs_roll_rad * 180.0 / M_PI,
                s.max_abs_pitch_rad * 180.0 / M_PI);
    std::printf("MPC: %ld ticks, %ld closed-form, %ld ALGLIB QP, %ld LQR fallbacks; mixer "
                "saturated on %ld physics ticks\n",
                s.controller.updates, s.controller.closed_form_solves, s.controller.qp_solves,
                s.controller.lqr_fallbacks, s.mixer_saturated_ticks);
  } else {
    std::printf("path: %.2f m in %.1f s\n", s.path_length_m, s.simulated_s);
  }
  if (d.has_estimate) {
    std::printf("estimate: ATE RMSE %.4f m (posyaw), %.4f m (no alignment); final drift %.3f %% "
                "of %.2f m; %s\n",
                d.ate_rmse_m, d.ate_unaligned_rmse_m, d.final_drift_percent, s.path_length_m,
                s.diverged ? ("diverged at " + std::to_string(s.divergence_t_s) + " s: " +
                              s.divergence_reason).c_str()
                           : "no divergence");
    std::printf("tracks: %ld feature-frames audited against the true landmarks, %.1f %% more "
                "than 3 px off\n",
                d.audited_feature_frames,
                d.audited_feature_frames > 0
                    ? 100.0 * static_cast<double>(d.off_feature_frames) / d.audited_feature_frames
                    : 0.0);
  }
  if (d.has_map) {
    const mapping::MapMetrics& m = d.map;
    std::printf("map: %zu voxels estimated, %zu reference (%.3f m); accuracy median %.4f m, "
                "p90 %.4f m, %.1f %% within 2 voxels; completeness median %.4f m, p90 %.4f m, "
                "%.1f %% within 2 voxels\n",
                m.estimate_voxels, m.reference_voxels, m.voxel_m, m.accuracy.median_m,
                m.accuracy.p90_m, 100.0 * m.accuracy.within_2_voxels, m.completeness.median_m,
                m.completeness.p90_m, 100.0 * m.completeness.within_2_voxels);
    std::printf("map time: fusing %.2f s (in the run), scoring %.2f s, files and figure %.2f s\n",
                d.map_fuse_s, d.map_score_s, d.map_write_s);
  }
  for (const CriterionResult& c : result.criteria) {
    std::printf("%s %s: %s (limit %s)\n", c.passed ? "PASS" : "FAIL", c.name.c_str(),
                c.measured.c_str(), c.limit.c_str());
  }
  std::printf("outcome: %s at %.2f s%s\n", OutcomeName(result.outcome), result.end_t_s,
              result.reason.empty() ? "" : (": " + result.reason).c_str());
}

int Run(const RunCommandOptions& options) {
  std::vector<ScenarioOverride> overrides;
  for (const std::string& assignment : options.set) {
    overrides.push_back(ParseScenarioOverride(assignment));
  }
  Scenario scenario = LoadScenarioFile(options.scenario, overrides);
  if (options.seed_given) scenario.seed = options.seed;
  const std::string out = options.out.empty()
                              ? "runs/" + scenario.name + "_seed" + std::to_string(scenario.seed)
                              : options.out;
  // Written into <out>.partial and renamed to <out> once complete: a run that fails leaves
  // nothing that looks like a result. A previous run at <out> is replaced, other folders refused.
  StagedDirectory run_dir(out, "result.json");
  RunOptions run;
  run.out_dir = run_dir.staging().string();
  run.overrides = options.set;
  std::unique_ptr<RunVideo> video;
  if (options.video) {
    if (scenario.control.feedback != "estimate") {
      std::cerr << "dve run: --video needs an estimator run (control.feedback: estimate)\n";
      return kExitBadInput;
    }
    video = std::make_unique<RunVideo>(run.out_dir + "/onboard.mp4", scenario.rates.camera_hz,
                                       IntrinsicsFor(scenario.render));
    run.frame_observer = [&video](const RgbdFrame& frame, const FeatureList& detections,
                                  const Estimator& estimator) {
      video->Add(frame, detections, estimator);
    };
  }
  if (!options.quiet) {
    run.on_start = [](const ClosedLoop& loop) { std::cout << loop.Wiring() << std::flush; };
  }
  ProgressDisplay progress("dve run", "s simulated", 10.0);
  if (!options.quiet) {
    run.on_progress = [&progress](const RunProgress& p) {
      char note[32];
      std::snprintf(note, sizeof note, "%.2fx real time", p.simulated_s / p.wall_s);
      progress.Update(p.simulated_s, p.duration_s, p.wall_s, note);
    };
  }
  const RunResult result = RunScenario(scenario, run);
  progress.Finish();
  if (!options.quiet) PrintResult(result);
  const int video_frames = video ? video->Finish() : 0;
  run_dir.Commit();
  if (video && !options.quiet) {
    std::printf("video: %s/onboard.mp4 (%d frames)\n", out.c_str(), video_frames);
  }
  if (!options.quiet) std::printf("run directory: %s\n", out.c_str());
  return result.passed() ? kExitSuccess : kExitCriteriaFailed;
}

}  // namespace

void AddRunCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "run", "Run a scenario through the closed loop and write its run directory");
  auto options = std::make_shared<RunCommandOptions>();
  command->add_option("scenario", options->scenario, "Scenario YAML file")
      ->default_str(kDefaultScenario);
  command->add_option("--seed", options->seed, "Root seed (overrides the scenario's)")
      ->each([options](const std::string&) { options->seed_given = true; });
  command->add_option("--set", options->set,
                      "Set a scenario key, checked like the file's own: "
                      "--set world.lighting.light_scale=0.3 (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command->add_option("--out", options->out,
                      "Run directory (default runs/<scenario name>_seed<seed>)");
  command->add_flag("--video", options->video,
                    "Also write onboard.mp4: the onboard view with features by modality beside "
                    "the colour-mapped depth");
  command->add_flag("--quiet", options->quiet,
                    "Print nothing but errors; the outcome is in result.json and the exit code");
  // Bad input of any kind (scenario, model, EGL, video writer) is reported and exits 2.
  command->callback([options, &exit_code] {
    exit_code = RunReportingErrors("dve run", options->scenario, [&] { return Run(*options); });
  });
}

}  // namespace dve::cli
