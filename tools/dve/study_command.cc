#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "sim/study/slurm_submission.h"
#include "sim/study/study_report.h"
#include "sim/study/study_runner.h"
#include "tools/dve/commands.h"
#include "tools/dve/progress_display.h"

namespace dve::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct StudyOptions {
  std::string study_file;
  std::string out;
  int jobs = 0;
  std::string shard;
  bool slurm = false;
  std::string partition;
  int max_parallel = 0;
  std::string report_dir;
};

std::string ExecutablePath() {
  return std::filesystem::read_symlink("/proc/self/exe").string();
}

// "I/N" -> (I, N).
std::pair<int, int> ParseShard(const std::string& text) {
  int index = 0, count = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &tail) != 2 || count < 1 ||
      index < 1 || index > count) {
    throw std::invalid_argument("--shard '" + text + "': expected I/N with 1 <= I <= N");
  }
  return {index, count};
}

int Report(const std::string& dir) {
  const StudyStatistics statistics = AggregateStudy(dir);
  if (statistics.missing > 0) {
    std::cerr << "dve study report: " << statistics.missing << " of "
              << statistics.manifest.runs.size() << " runs in '" << dir
              << "' have no result yet; finish them with `dve study "
              << statistics.manifest.study_file << " --out " << dir << "`\n";
    return kExitBadInput;
  }
  WriteStudyReport(statistics, dir);
  std::cout << StudyMarkdown(statistics);
  std::cout << "study report: " << dir << "/study.csv, study.md, study_boxplots.png, study.html\n";
  if (!statistics.meets_criteria()) {
    std::cout << "FAIL: a cell's success rate is below success_rate_min "
              << statistics.manifest.success_rate_min << "\n";
    return kExitCriteriaFailed;
  }
  return kExitSuccess;
}

int Study(const StudyOptions& options) {
  const StudyPlan plan = PlanStudy(options.study_file);
  const std::string out = options.out.empty() ? "runs/studies/" + plan.config.name : options.out;
  const std::string dve = ExecutablePath();
  const StudyManifest manifest = ManifestOf(plan, CurrentBuildId());
  PrepareStudyFolder(manifest, out);

  if (options.slurm) {
    SlurmOptions slurm{options.partition, options.max_parallel};
    const SlurmSubmission s = SubmitToSlurm(plan, out, dve, slurm);
    std::cout << "submitted " << plan.runs.size() << " runs as Slurm array job " << s.array_job_id
              << " (" << s.tasks << " tasks, " << s.array_script << ") and report job "
              << s.report_job_id << " after it (" << s.report_script << ")\n";
    return kExitSuccess;
  }

  std::vector<PlannedRun> runs = plan.runs;
  const bool sharded = !options.shard.empty();
  if (sharded) {
    const auto [index, count] = ParseShard(options.shard);
    runs = ShardOf(plan, index, count);
  }
  StudyRunnerOptions runner;
  runner.out_dir = out;
  runner.dve_binary = dve;
  runner.jobs = options.jobs > 0 ? options.jobs
                                 : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  runner.run_timeout_s = plan.config.run_timeout_s;
  ProgressDisplay progress("dve study " + plan.config.name, "runs", 1.0);
  runner.on_progress = [&progress](const StudyProgress& p) {
    progress.Update(p.finished, p.total, p.wall_s);
  };
  std::cout << "study " << plan.config.name << ": " << plan.cells.size() << " cells x "
            << plan.config.seeds.size() << " seeds = " << plan.runs.size() << " runs"
            << (sharded ? ", shard " + options.shard + " of them: " + std::to_string(runs.size())
                        : std::string())
            << ", " << runner.jobs << " at a time, into " << out << std::endl;
  const Clock::time_point start = Clock::now();
  const StudyRunCounts counts = RunStudyRuns(plan, manifest, runs, runner);
  progress.Finish();
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::cout << "ran " << counts.ran << " runs (" << counts.process_failed
            << " ended as timeout or error), " << counts.already_done << " were already done";
  if (counts.ran > 0) {
    std::printf("; %.1f s wall, %.1f runs per hour", wall_s, 3600.0 * counts.ran / wall_s);
  }
  std::cout << std::endl;
  if (sharded) {
    std::cout << "shard " << options.shard << " done; `dve study report " << out
              << "` aggregates once every shard is\n";
    return kExitSuccess;
  }
  return Report(out);
}

}  // namespace

void AddStudyCommand(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand(
      "study", "Run a Monte-Carlo study (seeds x a sweep of scenario keys) and report its "
               "success rates");
  auto options = std::make_shared<StudyOptions>();
  command->add_option("study", options->study_file, "Study YAML file");
  command->add_option("--out", options->out, "Study folder (default runs/studies/<name>)");
  command->add_option("--jobs", options->jobs, "Runs at a time (default: the number of cores)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--shard", options->shard,
                      "Run only slice I of N (I/N, 1-based): the runs whose index is I-1 mod N");
  command->add_flag("--slurm", options->slurm,
                    "Submit the study as a Slurm array job, with a report job after it");
  command->add_option("--partition", options->partition, "Slurm partition (with --slurm)");
  command->add_option("--max-parallel", options->max_parallel,
                      "Slurm array tasks running at once (with --slurm)")
      ->check(CLI::NonNegativeNumber);

  CLI::App* report = command->add_subcommand(
      "report", "Aggregate a study folder: study.csv, study.md, box plots, study.html");
  report->add_option("dir", options->report_dir, "Study folder")->required();
  report->callback([options, &exit_code] {
    exit_code = RunReportingErrors("dve study report", options->report_dir,
                                   [&] { return Report(options->report_dir); });
  });
  command->callback([command, options, &exit_code] {
    if (command->got_subcommand("report")) return;
    if (options->study_file.empty()) {
      std::cerr << "dve study: give a study file (or `dve study report DIR`)\n";
      exit_code = kExitBadInput;
      return;
    }
    if (options->slurm && !options->shard.empty()) {
      std::cerr << "dve study: --slurm and --shard exclude each other\n";
      exit_code = kExitBadInput;
      return;
    }
    exit_code = RunReportingErrors("dve study", options->study_file,
                                   [&] { return Study(*options); });
  });
}

}  // namespace dve::cli
