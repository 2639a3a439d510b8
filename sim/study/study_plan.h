#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario/study_config.h"

namespace dve {

/// One cell of a study: a base scenario with one value of every sweep axis.
struct StudyCell {
  int index = 0;
  std::string id;             ///< "cell_003": its folder under runs/
  std::string scenario_file;  ///< as the study names it
  std::string scenario_name;  ///< the scenario's `name`
  /// The sweep's value of each axis in this cell, in axis order (key path, YAML text).
  std::vector<std::pair<std::string, std::string>> sweep_values;
  /// What every run of the cell sets: the study's `set`, then its sweep values.
  std::vector<ScenarioOverride> overrides;
  /// "rectangle_flight_lowlight light_scale=0.3 gamma=0.5": for tables and plots.
  std::string label;
};

/// One run of a study: a cell and a seed, with its folder.
struct PlannedRun {
  int index = 0;  ///< position in the plan: cells in order, seeds in order within a cell
  int cell = 0;
  std::uint64_t seed = 0;
  std::string dir;  ///< relative to the study folder: runs/<cell id>/seed_<seed>
};

/// A study expanded into its runs. The order is fixed by the file, so `--shard I/N` and Slurm
/// array tasks name the same runs on every machine.
struct StudyPlan {
  StudyConfig config;
  std::string study_file;       ///< the file it came from
  std::uint64_t study_hash = 0;  ///< FNV-1a of the file's bytes
  std::vector<StudyCell> cells;
  std::vector<PlannedRun> runs;
};

/// Loads the study file (LoadStudyFile) and expands it: every base scenario x the grid of
/// sweep values (first axis outermost), each cell with every seed.
StudyPlan PlanStudy(const std::string& study_file);

/// The runs of shard `index` of `count` (1-based): every run whose index % count == index - 1.
std::vector<PlannedRun> ShardOf(const StudyPlan& plan, int index, int count);

/// The last component of a dotted key path (world.lighting.light_scale -> light_scale): what
/// labels and table columns call it.
std::string ShortKey(const std::string& key_path);

/// FNV-1a, 64 bits, of a byte string: a fingerprint of study files and builds, not a guard
/// against tampering.
std::uint64_t Fnv1a64(const std::string& bytes);
/// The same, of a file's bytes; throws std::runtime_error when it cannot be read.
std::uint64_t HashFile(const std::string& path);
std::string Hex(std::uint64_t value);

}  // namespace dve
