// `dve export` (a scenario's sensor streams as a dataset), `dve export-benchmark` (a set of them)
// and `dve replay` (the estimator on a dataset, written as a run directory).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "sim/dataset/export_benchmark.h"
#include "sim/dataset/export_scenario.h"
#include "sim/dataset/replay.h"
#include "sim/output/atomic_file.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/scenario/world_config.h"
#include "tools/dve/commands.h"
#include "tools/dve/progress_display.h"

namespace dve::cli {
namespace {

struct ExportArguments {
  std::string scenario;
  std::string format;
  std::string out;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::vector<std::string> set;
};

int Export(const ExportArguments& args) {
  std::vector<ScenarioOverride> overrides;
  for (const std::string& assignment : args.set) {
    overrides.push_back(ParseScenarioOverride(assignment));
  }
  Scenario scenario = LoadScenarioFile(args.scenario, overrides);
  if (args.seed_given) scenario.seed = args.seed;
  dataset::ExportOptions options;
  options.format = dataset::ParseFormat(args.format);
  options.out = args.out;
  ProgressDisplay progress("dve export", "s simulated", 10.0);
  options.on_progress = [&progress](double simulated_s, double duration_s, double wall_s) {
    progress.Update(simulated_s, duration_s, wall_s, "");
  };
  const dataset::ExportSummary s = dataset::ExportScenario(scenario, options);
  progress.Finish();
  std::printf("exported %s (seed %llu) as %s: %ld frames, %ld IMU samples, %ld ground-truth "
              "poses, %d files in %s\n",
              scenario.name.c_str(), static_cast<unsigned long long>(scenario.seed),
              args.format.c_str(), s.frames, s.imu_samples, s.ground_truth_samples, s.files,
              args.out.c_str());
  std::printf("%.2f s simulated in %.2f s wall: %.1f frames written per second\n",
              s.simulated_s, s.wall_s, s.frames / s.wall_s);
  if (!s.stop_reason.empty()) {
    std::printf("the run stopped early at %.2f s (%s): the dataset ends there\n", s.simulated_s,
                s.stop_reason.c_str());
  }
  return kExitSuccess;
}

struct ExportBenchmarkArguments {
  std::string set_file = "scenarios/benchmarks/dark_rooms.yaml";
  std::string format = "euroc";
  std::string out;
  std::vector<std::string> only;
  std::vector<std::string> set;
};

int ExportBenchmark(const ExportBenchmarkArguments& args) {
  const BenchmarkSetConfig set = LoadBenchmarkSetFile(ResolveRepositoryPath(args.set_file));
  dataset::BenchmarkExportOptions options;
  options.format = dataset::ParseFormat(args.format);
  options.out = args.out;
  options.only = args.only;
  for (const std::string& assignment : args.set) {
    options.set.push_back(ParseScenarioOverride(assignment));
  }
  ProgressDisplay progress("dve export-benchmark", "s simulated", 10.0);
  options.on_sequence = [&progress](const std::string& name, int index, int count) {
    progress.Finish();
    std::printf("sequence %d of %d: %s\n", index, count, name.c_str());
    std::fflush(stdout);
  };
  options.on_progress = [&progress](double simulated_s, double duration_s, double wall_s) {
    progress.Update(simulated_s, duration_s, wall_s, "");
  };
  const dataset::BenchmarkExportSummary s = dataset::ExportBenchmark(set, options);
  progress.Finish();
  std::printf("exported %d sequence(s) of %s as %s into %s (%d of %zu now there; README.md and "
              "manifest.sha256 written)\n",
              s.exported, set.name.c_str(), args.format.c_str(), args.out.c_str(), s.in_folder,
              set.sequences.size());
  std::printf("%ld frames in %.2f s wall: %.1f frames written per second\n", s.frames,
              s.export_wall_s, s.frames / s.export_wall_s);
  return kExitSuccess;
}

struct ReplayArguments {
  std::string dataset;
  std::string format;
  std::string calib;
  std::string out;
};

int Replay(const ReplayArguments& args) {
  const dataset::Format format = dataset::ParseFormat(args.format);
  const std::unique_ptr<dataset::DatasetReader> reader =
      dataset::OpenDataset(format, args.dataset);
  const dataset::ReplaySetup setup = dataset::LoadReplaySetup(args.dataset, *reader, args.calib);
  std::string name = std::filesystem::path(args.dataset).filename().string();
  if (name.empty()) name = std::filesystem::path(args.dataset).parent_path().filename().string();
  const std::string out = args.out.empty() ? "runs/replay_" + name : args.out;
  std::printf("replay %s (%s): %zu frames, %zu IMU samples, %zu ground-truth poses\n  %s\n",
              args.dataset.c_str(), args.format.c_str(), reader->frame_times().size(),
              reader->imu().size(), reader->ground_truth().size(), setup.description.c_str());
  std::fflush(stdout);
  StagedDirectory run_dir(out, "result.json");
  const RunResult result = dataset::Replay(*reader, setup, run_dir.staging().string());
  run_dir.Commit();
  const RunDiagnostics& d = result.diagnostics;
  const long frames = d.summary.camera_frames;
  std::printf("time: front end %.2f s, filter %.2f s (%.2f ms a frame together, %ld frames); "
              "reading the frames %.2f s\n",
              d.timing.front_end_s, d.timing.filter_s,
              frames > 0 ? 1e3 * (d.timing.front_end_s + d.timing.filter_s) / frames : 0.0,
              frames, d.frame_load_s);
  if (d.has_estimate) {
    std::printf("estimate: ATE RMSE %.4f m (posyaw), %.4f m (no alignment); final drift %.3f %% "
                "of %.2f m\n",
                d.ate_rmse_m, d.ate_unaligned_rmse_m, d.final_drift_percent,
                result.metrics.distance_travelled_m);
  }
  for (const CriterionResult& c : result.criteria) {
    std::printf("%s %s: %s (limit %s)\n", c.passed ? "PASS" : "FAIL", c.name.c_str(),
                c.measured.c_str(), c.limit.c_str());
  }
  std::printf("outcome: %s at %.2f s%s\nrun directory: %s\n", OutcomeName(result.outcome),
              result.end_t_s, result.reason.empty() ? "" : (": " + result.reason).c_str(),
              out.c_str());
  return result.passed() ? kExitSuccess : kExitCriteriaFailed;
}

}  // namespace

void AddExportCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "export", "Run a scenario and write what its onboard sensors produced as a dataset");
  auto args = std::make_shared<ExportArguments>();
  command->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  command->add_option("--format", args->format, "Dataset format: euroc, tum or rosbag")
      ->required();
  command->add_option("--out", args->out, "Dataset folder (appears only when complete)")
      ->required();
  command->add_option("--seed", args->seed, "Root seed (overrides the scenario's)")
      ->each([args](const std::string&) { args->seed_given = true; });
  command->add_option("--set", args->set, "Set a scenario key (KEY=VALUE), as for dve run");
  command->callback([args, &exit_code] {
    exit_code = RunReportingErrors("dve export", args->scenario, [&] { return Export(*args); });
  });
}

void AddExportBenchmarkCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "export-benchmark", "Export the sequences of a benchmark set, each as dve export does");
  auto args = std::make_shared<ExportBenchmarkArguments>();
  command->add_option("set_file", args->set_file,
                      "Benchmark set file (default scenarios/benchmarks/dark_rooms.yaml)");
  command->add_option("--out", args->out, "Set folder (new, empty, or a set made alike)")
      ->required();
  command->add_option("--format", args->format, "Dataset format: euroc (default), tum or rosbag");
  command->add_option("--only", args->only, "Export only this sequence (repeatable)");
  command->add_option("--set", args->set,
                      "Set a scenario key on every sequence (KEY=VALUE, repeatable)");
  command->callback([args, &exit_code] {
    exit_code = RunReportingErrors("dve export-benchmark", args->set_file,
                                   [&] { return ExportBenchmark(*args); });
  });
}

void AddReplayCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "replay", "Run the estimator open-loop on a dataset and write a run directory");
  auto args = std::make_shared<ReplayArguments>();
  command->add_option("dataset", args->dataset, "Dataset folder (or a .bag file)")->required();
  command->add_option("--format", args->format, "Dataset format: euroc, tum or rosbag")
      ->required();
  command->add_option("--calib", args->calib,
                      "Kalibr camchain (intrinsics, T_cam_imu) instead of the dataset's");
  command->add_option("--out", args->out, "Run directory (default runs/replay_<dataset>)");
  command->callback([args, &exit_code] {
    exit_code = RunReportingErrors("dve replay", args->dataset, [&] { return Replay(*args); });
  });
}

}  // namespace dve::cli
