#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/study/study_folder.h"
#include "sim/study/study_plan.h"

namespace dve {

struct StudyProgress {
  int finished = 0;   ///< runs with a result, including those found from an earlier call
  int total = 0;      ///< runs asked for (the shard's)
  double wall_s = 0;  ///< since the call began [s]
};

struct StudyRunnerOptions {
  std::string out_dir;     ///< the study folder (PrepareStudyFolder made it)
  std::string dve_binary;  ///< the `dve` executable each run is a process of
  int jobs = 1;            ///< runs at a time
  double run_timeout_s = 1800.0;
  std::function<void(const StudyProgress&)> on_progress;  ///< after every finished run
};

struct StudyRunCounts {
  int asked = 0;           ///< runs in the list
  int already_done = 0;    ///< skipped: a valid result.json was there
  int ran = 0;             ///< run now
  int process_failed = 0;  ///< of those, recorded as timeout or error
};

/// Runs each of `runs` that has no finished result, each in its own process
/// (`dve run SCENARIO --seed S --set ... --out DIR --quiet`, output in DIR.log), `jobs` at a
/// time. A run's folder is cleared before it starts, so an interrupted run leaves nothing that
/// counts. The run writes its own result.json; when its process dies (a signal, an exit code
/// other than 0 and 1, no result) or overruns the timeout (it is then killed), the runner
/// writes one with outcome `error` or `timeout`, and the study goes on. Children die with the
/// runner (PR_SET_PDEATHSIG), so a killed study leaves no run going.
StudyRunCounts RunStudyRuns(const StudyPlan& plan, const StudyManifest& manifest,
                            const std::vector<PlannedRun>& runs,
                            const StudyRunnerOptions& options);

}  // namespace dve
