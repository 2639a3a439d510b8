#pragma once

#include <string>

#include "sim/study/study_plan.h"

namespace dve {

struct SlurmOptions {
  std::string partition;  ///< "" for the cluster's default
  int max_parallel = 0;   ///< array tasks running at once (%K); 0 for no limit
};

/// What was written and submitted.
struct SlurmSubmission {
  std::string array_script;   ///< <out>/slurm/array.sbatch
  std::string report_script;  ///< <out>/slurm/report.sbatch
  std::string array_job_id;
  std::string report_job_id;
  int tasks = 0;
};

/// The number of array tasks for a plan: one per run, at most 1000 (Slurm's default
/// MaxArraySize is 1001); task k then runs shard k+1 of that many.
int SlurmTaskCount(const StudyPlan& plan);

/// Writes the sbatch scripts into <out_dir>/slurm and submits them with `sbatch --parsable`:
/// an array job whose task SLURM_ARRAY_TASK_ID runs `dve study STUDY --out DIR --shard
/// (ID+1)/T --jobs 1`, and a report job (`dve study report DIR`) that depends on it
/// (afterany, so a failed task still gets its study reported). All paths are absolute.
/// Throws std::runtime_error with sbatch's message when a submission fails.
SlurmSubmission SubmitToSlurm(const StudyPlan& plan, const std::string& out_dir,
                              const std::string& dve_binary, const SlurmOptions& options);

}  // namespace dve
