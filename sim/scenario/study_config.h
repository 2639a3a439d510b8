#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario/scenario_yaml.h"

namespace dve {

/// One axis of a study's sweep: a scenario key and the values it takes, in file order.
struct SweepAxis {
  std::string key_path;                 ///< dotted scenario key, e.g. world.lighting.light_scale
  std::vector<std::string> values_yaml;  ///< each value as YAML text
};

/// A Monte-Carlo study (README "Monte-Carlo studies"): base scenarios, seeds, a grid sweep over
/// scenario keys, and the success rate each cell must reach. Loaded by LoadStudyFile.
struct StudyConfig {
  std::string name;         ///< identifier: a-z, 0-9 and '_'
  std::string description;  ///< free text for people
  /// Scenario files; relative paths are relative to the repository root (as model paths).
  std::vector<std::string> scenarios;
  std::vector<std::uint64_t> seeds;     ///< every cell runs each of them, in this order
  std::vector<ScenarioOverride> set;    ///< keys set in every run (e.g. a lower resolution)
  std::vector<SweepAxis> sweep;         ///< the grid: every combination of every axis
  double success_rate_min = 0.0;        ///< each cell's pass rate must reach it; 0 unchecked
  double run_timeout_s = 1800.0;        ///< wall time after which a run is killed [s]
};

/// Reads a study file strictly: an unknown or duplicate key, a wrong type or a value out of
/// range is an error naming the file, the line and the key. Every cell's scenario is then
/// loaded with its overrides, so a sweep key that the scenario loader refuses fails here, before
/// anything runs. Throws ScenarioError listing every problem.
StudyConfig LoadStudyFile(const std::string& path);
/// The same from YAML text; `file_label` names it in messages.
StudyConfig LoadStudyYaml(const std::string& text, const std::string& file_label);

}  // namespace dve
