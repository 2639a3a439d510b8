#include <opencv2/core.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "sim/loop/closed_loop.h"
#include "sim/render/renderer.h"
#include "sim/loop/pass_criteria.h"
#include "sim/output/atomic_file.h"
#include "sim/scenario/scenario_yaml.h"
#include "tools/dve/commands.h"
#include "tools/dve/run_output.h"
#include "tools/dve/run_video.h"

namespace dve::cli {
namespace {

constexpr const char* kDefaultScenario = "scenarios/rectangle_flight_lowlight.yaml";

struct RunOptions {
  std::string scenario = kDefaultScenario;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string out;
  bool video = false;
};

int Run(const RunOptions& options) {
  cv::setNumThreads(1);  // determinism: no OpenCV worker threads in a run
  Scenario scenario = LoadScenarioFile(options.scenario);
  if (options.seed_given) scenario.seed = options.seed;
  const std::string out = options.out.empty()
                              ? "runs/" + scenario.name + "_seed" + std::to_string(scenario.seed)
                              : options.out;

  // Written into <out>.partial and renamed to <out> once complete: a run that fails leaves
  // nothing that looks like a result. A previous run at <out> is replaced, other folders refused.
  StagedDirectory run_dir(out, "report.json");
  RunRecorder recorder(run_dir.staging().string());
  recorder.WriteText("scenario.yaml", ScenarioToYaml(scenario));
  const std::unique_ptr<ClosedLoop> loop = ClosedLoop::ForScenario(scenario, &recorder);
  std::cout << loop->Wiring() << std::flush;
  std::unique_ptr<RunVideo> video;
  if (options.video) {
    if (loop->estimator() == nullptr) {
      std::cerr << "dve run: --video needs an estimator run (control.feedback: estimate)\n";
      return kExitBadInput;
    }
    video = std::make_unique<RunVideo>(recorder.directory() + "/onboard.mp4",
                                       scenario.rates.camera_hz, IntrinsicsFor(scenario.render));
    loop->ObserveFrames([&video](const RgbdFrame& frame, const FeatureList& detections,
                                 const Estimator& estimator) {
      video->Add(frame, detections, estimator);
    });
  }

  const auto start = std::chrono::steady_clock::now();
  loop->Run();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const LoopSummary& s = loop->summary();
  recorder.WriteReport(scenario.name, scenario.seed, loop->variant(), s);

  std::printf("simulated %.3f s in %.3f s wall: %.2fx real time\n", s.simulated_s, wall_s,
              s.simulated_s / wall_s);
  const LoopTiming& t = loop->timing();
  const double parts = t.physics_s + t.render_s + t.sensors_s + t.front_end_s + t.filter_s +
                       t.control_s;
  std::printf("time: render %.2f s, sensor models %.2f s, front end %.2f s, filter %.2f s, "
              "control %.2f s, physics %.2f s, other %.2f s\n",
              t.render_s, t.sensors_s, t.front_end_s, t.filter_s, t.control_s, t.physics_s,
              wall_s - parts);
  if (loop->variant() != "handheld_path") {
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
  recorder.Flush();
  std::optional<RunScore> score;
  if (loop->estimator() != nullptr) {
    score = ScoreRun(recorder.directory());
    std::printf("estimate: ATE RMSE %.4f m (posyaw), %.4f m (no alignment); final drift %.3f %% "
                "of %.2f m; %s\n",
                score->posyaw.ate.translation_m.rmse, score->none.ate.translation_m.rmse,
                score->posyaw.drift.final_error_percent,
                score->posyaw.drift.distance_travelled_m,
                s.diverged ? ("diverged at " + std::to_string(s.divergence_t_s) + " s: " +
                              s.divergence_reason).c_str()
                           : "no divergence");
    // The track audit (frames.csv): tracked features against their true landmarks.
    long audited = 0, off = 0;
    for (const FrameRecord& f : loop->frames()) {
      audited += f.audit.audited;
      off += f.audit.off;
    }
    std::printf("tracks: %ld feature-frames audited against the true landmarks, %.1f %% more "
                "than 3 px off\n",
                audited, audited > 0 ? 100.0 * static_cast<double>(off) / audited : 0.0);
  }
  const std::vector<CriterionResult> criteria =
      CheckPassCriteria(scenario, s, score ? &score->criteria : nullptr);
  if (score) WriteRunOutput(scenario, *loop, *score, criteria, recorder.directory());
  bool passed = true;
  for (const CriterionResult& c : criteria) {
    std::printf("%s %s: %s (limit %s)\n", c.passed ? "PASS" : "FAIL", c.name.c_str(),
                c.measured.c_str(), c.limit.c_str());
    passed = passed && c.passed;
  }
  const int video_frames = video ? video->Finish() : 0;
  run_dir.Commit();
  if (video) std::printf("video: %s/onboard.mp4 (%d frames)\n", out.c_str(), video_frames);
  std::printf("run directory: %s\n", out.c_str());
  return passed ? kExitSuccess : kExitCriteriaFailed;
}

}  // namespace

void AddRunCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "run", "Run a scenario through the closed loop and write its run directory");
  auto options = std::make_shared<RunOptions>();
  command->add_option("scenario", options->scenario, "Scenario YAML file")
      ->default_str(kDefaultScenario);
  command->add_option("--seed", options->seed, "Root seed (overrides the scenario's)")
      ->each([options](const std::string&) { options->seed_given = true; });
  command->add_option("--out", options->out,
                      "Run directory (default runs/<scenario name>_seed<seed>)");
  command->add_flag("--video", options->video,
                    "Also write onboard.mp4: the onboard view with features by modality beside "
                    "the colour-mapped depth");
  // Bad input of any kind (scenario, model, EGL, video writer) is reported and exits 2.
  command->callback([options, &exit_code] {
    exit_code = RunReportingErrors("dve run", options->scenario, [&] { return Run(*options); });
  });
}

}  // namespace dve::cli
