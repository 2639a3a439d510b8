#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

/// Subcommands of `dve`. Each Add*Command registers one subcommand on `app`; when it runs, its
/// callback stores the process exit code in `exit_code`.
namespace dve::cli {

/// Process exit codes of `dve` (README: Exit codes).
enum ExitCode : int {
  kExitSuccess = 0,         ///< the command did what was asked
  kExitCriteriaFailed = 1,  ///< a run completed but failed its scenario's pass criteria
  kExitBadInput = 2,        ///< bad usage, bad configuration or unreadable input; nothing ran
};

/// Runs a subcommand's body and turns what it throws into kExitBadInput with one message on
/// stderr: a scenario's own errors as they are (they name file and line), a configuration error
/// found later prefixed with the scenario path, anything else with the command's name.
int RunReportingErrors(const std::string& command_name, const std::string& scenario_path,
                       const std::function<int()>& body);

/// Project version, git commit, MuJoCo and OpenCV versions, one per line.
std::string VersionText();

void AddValidateCommand(CLI::App& app, int& exit_code);
void AddRunCommand(CLI::App& app, int& exit_code);
/// `dve study` and `dve study report`.
void AddStudyCommand(CLI::App& app, int& exit_code);
void AddBenchMpcCommand(CLI::App& app, int& exit_code);
void AddBenchFlightCommand(CLI::App& app, int& exit_code);
/// `dve bench sensors`, `dve calibrate dark-noise` and `dve sensors`.
void AddBenchSensorsCommand(CLI::App& app, int& exit_code);
void AddCalibrateCommand(CLI::App& app, int& exit_code);
void AddSensorsCommand(CLI::App& app, int& exit_code);
/// `dve render` and `dve bench render`.
void AddRenderCommand(CLI::App& app, int& exit_code);
void AddScoreCommand(CLI::App& app, int& exit_code);
void AddBenchFilterCommand(CLI::App& app, int& exit_code);
void AddBenchFeaturesCommand(CLI::App& app, int& exit_code);
void AddEvalFeaturesCommand(CLI::App& app, int& exit_code);
/// `dve export`, `dve export-benchmark` and `dve replay` (sim/dataset).
void AddExportCommand(CLI::App& app, int& exit_code);
void AddExportBenchmarkCommand(CLI::App& app, int& exit_code);
void AddReplayCommand(CLI::App& app, int& exit_code);

/// The `dve bench` group, created on first use: each benchmark registers itself as
/// `dve bench <what>` under it, so the group exists only once a benchmark does.
inline CLI::App& BenchGroup(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == "bench") return *sub;
  }
  CLI::App* bench = app.add_subcommand("bench", "Speed benchmarks, each against a baseline");
  bench->require_subcommand(1);
  return *bench;
}

}  // namespace dve::cli
