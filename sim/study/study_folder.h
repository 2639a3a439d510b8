#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/run/run_result.h"
#include "sim/study/study_plan.h"

namespace dve {

/// A study folder that cannot be used as asked (another study's or another build's results,
/// an unreadable manifest).
class StudyFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a study folder holds, from its study.json: the plan it was made for and the build
/// that runs it. Everything `dve study report` needs, without the study file.
struct StudyManifest {
  std::string name;
  std::string study_file;
  std::string study_hash;  ///< Hex(StudyPlan::study_hash)
  std::string build_id;    ///< Hex of the dve executable's FNV-1a
  double success_rate_min = 0.0;
  std::vector<StudyCell> cells;  ///< overrides are not kept (sweep_values are)
  std::vector<PlannedRun> runs;
};

StudyManifest ManifestOf(const StudyPlan& plan, const std::string& build_id);

/// Makes `out_dir` the folder of `plan` run by `build_id`: writes study.json when the folder is
/// new or empty, and otherwise checks that its study.json names the same study file contents
/// and the same build. Throws StudyFolderError when not, so results are never mixed.
void PrepareStudyFolder(const StudyManifest& manifest, const std::string& out_dir);

/// Reads `out_dir`/study.json. Throws StudyFolderError when it is missing or unreadable.
StudyManifest ReadStudyManifest(const std::string& out_dir);

/// The finished result of a run, or nothing when its folder has no readable result.json for
/// this run (never started, interrupted, or corrupt: all of them are re-run).
std::optional<RunResult> FinishedResult(const std::string& out_dir, const StudyManifest& manifest,
                                        const PlannedRun& run);

/// The identity of the running executable: Hex of the FNV-1a of /proc/self/exe's bytes.
std::string CurrentBuildId();

}  // namespace dve
