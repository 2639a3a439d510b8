#include "sim/study/slurm_submission.h"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "sim/output/atomic_file.h"
#include "sim/output/shell_quote.h"

namespace dve {
namespace {

std::string Absolute(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

// Runs `command` through the shell and returns its trimmed stdout; throws with its output
// (stderr included) when it fails.
std::string Capture(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run: " + command);
  std::string output;
  std::array<char, 512> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(command + " failed" +
                             (WIFEXITED(status) && WEXITSTATUS(status) == 127
                                  ? " (sbatch not found: is Slurm's client installed?)"
                                  : "") +
                             ": " + output);
  }
  return output;
}

std::string Header(const std::string& job_name, const SlurmOptions& options,
                   const std::string& log_pattern) {
  std::string header = "#!/bin/bash\n#SBATCH --job-name=" + job_name + "\n";
  header += "#SBATCH --ntasks=1 --cpus-per-task=1\n";
  header += "#SBATCH --output=" + log_pattern + "\n";
  if (!options.partition.empty()) header += "#SBATCH --partition=" + options.partition + "\n";
  return header;
}

}  // namespace

int SlurmTaskCount(const StudyPlan& plan) {
  return std::max(1, std::min(static_cast<int>(plan.runs.size()), 1000));
}

SlurmSubmission SubmitToSlurm(const StudyPlan& plan, const std::string& out_dir,
                              const std::string& dve_binary, const SlurmOptions& options) {
  const std::string dir = Absolute(out_dir);
  const std::string slurm_dir = dir + "/slurm";
  std::filesystem::create_directories(slurm_dir + "/logs");
  SlurmSubmission submission;
  submission.tasks = SlurmTaskCount(plan);
  const std::string dve = ShellQuoted(Absolute(dve_binary));
  const std::string study = ShellQuoted(Absolute(plan.study_file));

  std::string array = Header("dve_" + plan.config.name, options, slurm_dir + "/logs/run_%A_%a.log");
  array += "#SBATCH --array=0-" + std::to_string(submission.tasks - 1) +
           (options.max_parallel > 0 ? "%" + std::to_string(options.max_parallel) : "") + "\n";
  array += "# Task k runs shard k+1 of " + std::to_string(submission.tasks) +
           ": the runs whose index in the plan is k modulo that.\n";
  array += "set -euo pipefail\n";
  array += "exec " + dve + " study " + study + " --out " + ShellQuoted(dir) +
           " --shard \"$((SLURM_ARRAY_TASK_ID + 1))/" + std::to_string(submission.tasks) +
           "\" --jobs 1\n";
  submission.array_script = slurm_dir + "/array.sbatch";
  WriteFileAtomically(submission.array_script, array);

  std::string report =
      Header("dve_" + plan.config.name + "_report", options, slurm_dir + "/logs/report_%j.log");
  report += "set -euo pipefail\n";
  report += "exec " + dve + " study report " + ShellQuoted(dir) + "\n";
  submission.report_script = slurm_dir + "/report.sbatch";
  WriteFileAtomically(submission.report_script, report);

  submission.array_job_id = Capture("sbatch --parsable " + ShellQuoted(submission.array_script));
  submission.report_job_id =
      Capture("sbatch --parsable --dependency=afterany:" + submission.array_job_id + " " +
              ShellQuoted(submission.report_script));
  return submission;
}

}  // namespace dve
