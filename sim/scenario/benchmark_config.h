#pragma once

#include <string>
#include <vector>

#include "sim/scenario/scenario_yaml.h"

namespace dve {

/// One sequence of a benchmark set: a scenario file and the keys that make it this sequence.
struct BenchmarkSequence {
  std::string name;         ///< its folder in the set: a-z, 0-9 and '_'
  std::string scenario;     ///< scenario file; relative to the repository root
  std::string description;  ///< what it shows, for the set's README
  std::vector<ScenarioOverride> set;  ///< keys set as `dve export --set` sets them
};

/// A set of benchmark sequences (README "Benchmark sets"), exported by `dve export-benchmark`.
struct BenchmarkSetConfig {
  std::string name;         ///< a-z, 0-9 and '_'
  std::string description;  ///< for the set's README
  std::vector<BenchmarkSequence> sequences;  ///< in file order, names unique
};

/// Reads a benchmark set file strictly: an unknown or duplicate key, a wrong type, a missing
/// name or scenario, a repeated sequence name is an error naming the file, the line and the
/// key. Every sequence's scenario is then loaded with its keys, so a bad key fails here,
/// before anything runs. Throws ScenarioError listing every problem.
BenchmarkSetConfig LoadBenchmarkSetFile(const std::string& path);
/// The same from YAML text; `file_label` names it in messages.
BenchmarkSetConfig LoadBenchmarkSetYaml(const std::string& text, const std::string& file_label);

}  // namespace dve
