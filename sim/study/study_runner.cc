#include "sim/study/study_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "sim/output/atomic_file.h"
#include "sim/scenario/world_config.h"

namespace dve {
namespace {

using Clock = std::chrono::steady_clock;

struct ActiveRun {
  PlannedRun run;
  pid_t pid = -1;
  Clock::time_point start;
  bool killed_for_timeout = false;
};

std::vector<std::string> RunArguments(const StudyPlan& plan, const PlannedRun& run,
                                      const std::string& run_dir, const std::string& binary) {
  const StudyCell& cell = plan.cells[run.cell];
  std::vector<std::string> args = {binary, "run", ResolveRepositoryPath(cell.scenario_file),
                                   "--seed", std::to_string(run.seed)};
  for (const ScenarioOverride& o : cell.overrides) {
    args.push_back("--set");
    args.push_back(o.key_path + "=" + o.value_yaml);
  }
  args.insert(args.end(), {"--out", run_dir, "--quiet"});
  return args;
}

// Starts one run's process with its output in the log file given.
pid_t Spawn(const std::vector<std::string>& args, const std::string& log_path) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid > 0) return pid;
  // Child: only async-signal-safe calls until exec.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // the runner died before prctl took effect
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (log >= 0) {
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    ::close(log);
  }
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  ::_exit(127);
}

// The result of a run whose process gave none: its outcome and why.
RunResult ProcessFailure(const StudyPlan& plan, const PlannedRun& run, RunOutcome outcome,
                         const std::string& reason) {
  const StudyCell& cell = plan.cells[run.cell];
  RunResult r;
  r.scenario = cell.scenario_name;
  r.seed = run.seed;
  r.variant = "";
  for (const ScenarioOverride& o : cell.overrides) r.overrides.push_back(o.key_path + "=" + o.value_yaml);
  r.outcome = outcome;
  r.reason = reason;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.metrics = {nan, nan, nan, nan, nan, nan, nan, nan, nan};
  return r;
}

std::string DescribeStatus(int status) {
  if (WIFSIGNALED(status)) {
    return "killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  }
  if (WIFEXITED(status)) {
    return WEXITSTATUS(status) == 127 ? "exit code 127 (could not start dve)"
                                      : "exit code " + std::to_string(WEXITSTATUS(status));
  }
  return "stopped with status " + std::to_string(status);
}

}  // namespace

StudyRunCounts RunStudyRuns(const StudyPlan& plan, const StudyManifest& manifest,
                            const std::vector<PlannedRun>& runs,
                            const StudyRunnerOptions& options) {
  StudyRunCounts counts;
  counts.asked = static_cast<int>(runs.size());
  std::vector<PlannedRun> pending;
  for (const PlannedRun& run : runs) {
    if (FinishedResult(options.out_dir, manifest, run)) {
      ++counts.already_done;
    } else {
      pending.push_back(run);
    }
  }
  const Clock::time_point start = Clock::now();
  int finished = counts.already_done;
  const auto report = [&] {
    if (options.on_progress) {
      options.on_progress(
          {finished, counts.asked, std::chrono::duration<double>(Clock::now() - start).count()});
    }
  };
  report();

  std::vector<ActiveRun> active;
  std::size_t next = 0;
  const int jobs = std::max(1, options.jobs);
  while (next < pending.size() || !active.empty()) {
    while (next < pending.size() && static_cast<int>(active.size()) < jobs) {
      const PlannedRun& run = pending[next++];
      const std::string run_dir = options.out_dir + "/" + run.dir;
      // What an interrupted attempt left: its folder, or the staging folder of `dve run`.
      std::filesystem::remove_all(run_dir);
      std::filesystem::remove_all(run_dir + ".partial");
      std::filesystem::create_directories(std::filesystem::path(run_dir).parent_path());
      const pid_t pid =
          Spawn(RunArguments(plan, run, run_dir, options.dve_binary), run_dir + ".log");
      active.push_back({run, pid, Clock::now(), false});
    }
    bool any_exited = false;
    for (std::size_t i = 0; i < active.size();) {
      ActiveRun& a = active[i];
      int status = 0;
      const pid_t done = ::waitpid(a.pid, &status, WNOHANG);
      if (done == 0) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - a.start).count();
        if (!a.killed_for_timeout && elapsed > options.run_timeout_s) {
          ::kill(a.pid, SIGKILL);
          a.killed_for_timeout = true;
        }
        ++i;
        continue;
      }
      const std::string run_dir = options.out_dir + "/" + a.run.dir;
      const bool normal_exit = WIFEXITED(status) && (WEXITSTATUS(status) == 0 ||
                                                     WEXITSTATUS(status) == 1);
      if (a.killed_for_timeout || !normal_exit ||
          !FinishedResult(options.out_dir, manifest, a.run)) {
        char timeout[96];
        std::snprintf(timeout, sizeof timeout, "killed after run_timeout_s %.0f s",
                      options.run_timeout_s);
        const RunResult failure =
            a.killed_for_timeout
                ? ProcessFailure(plan, a.run, RunOutcome::kTimeout, timeout)
                : ProcessFailure(plan, a.run, RunOutcome::kError,
                                 DescribeStatus(status) + (normal_exit ? ", no result.json" : "") +
                                     " (see " + a.run.dir + ".log)");
        std::filesystem::create_directories(run_dir);
        WriteFileAtomically(run_dir + "/result.json", RunResultToJson(failure));
        ++counts.process_failed;
      }
      ++counts.ran;
      ++finished;
      any_exited = true;
      active.erase(active.begin() + static_cast<std::ptrdiff_t>(i));
      report();
    }
    if (!any_exited) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return counts;
}

}  // namespace dve
