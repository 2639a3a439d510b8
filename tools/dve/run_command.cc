#include <opencv2/core.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "sim/loop/closed_loop.h"
#include "sim/loop/pass_criteria.h"
#include "sim/scenario/scenario_yaml.h"
#include "tools/dve/commands.h"

namespace dve::cli {
namespace {

constexpr const char* kDefaultScenario = "scenarios/rectangle_flight_lowlight.yaml";

struct RunOptions {
  std::string scenario = kDefaultScenario;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string out;
};

int Run(const RunOptions& options) {
  cv::setNumThreads(1);  // determinism: no OpenCV worker threads in a run
  Scenario scenario;
  try {
    scenario = LoadScenarioFile(options.scenario);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  if (options.seed_given) scenario.seed = options.seed;
  const std::string out = options.out.empty()
                              ? "runs/" + scenario.name + "_seed" + std::to_string(scenario.seed)
                              : options.out;

  RunRecorder recorder(out);
  recorder.WriteText("scenario.yaml", ScenarioToYaml(scenario));
  std::unique_ptr<ClosedLoop> loop;
  try {
    loop = ClosedLoop::ForScenario(scenario, &recorder);
  } catch (const MujocoError& e) {
    std::cerr << "dve run: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cout << loop->Wiring() << std::flush;

  const auto start = std::chrono::steady_clock::now();
  loop->Run();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const LoopSummary& s = loop->summary();
  recorder.WriteReport(scenario.name, scenario.seed, loop->variant(), s);

  std::printf("simulated %.3f s in %.3f s wall: %.1fx real time\n", s.simulated_s, wall_s,
              s.simulated_s / wall_s);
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
  bool passed = true;
  for (const CriterionResult& c : CheckPassCriteria(scenario, s)) {
    std::printf("%s %s: %s (limit %s)\n", c.passed ? "PASS" : "FAIL", c.name.c_str(),
                c.measured.c_str(), c.limit.c_str());
    passed = passed && c.passed;
  }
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
  command->callback([options, &exit_code] { exit_code = Run(*options); });
}

}  // namespace dve::cli
