#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sim/dataset/dataset.h"
#include "sim/scenario/benchmark_config.h"

namespace dve::dataset {

/// What marks a folder as a benchmark set (written first): the set's name, the format and the
/// keys set on every sequence. A set folder holds only sequences made alike.
inline constexpr const char* kBenchmarkMarkerFile = "dve_benchmark.json";
/// The set's description of its sequences, written when they are all in place.
inline constexpr const char* kBenchmarkReadmeFile = "README.md";

struct BenchmarkExportOptions {
  Format format = Format::kEuroc;
  std::filesystem::path out;  ///< the set folder: new, empty, or a set of the same kind
  /// Sequence names to export (all when empty); each must be the set's.
  std::vector<std::string> only;
  /// Keys set on every sequence after its own (`--set`, e.g. a shorter duration_s).
  std::vector<ScenarioOverride> set;
  /// Called before each sequence: its name, its position (1-based) and the count.
  std::function<void(const std::string&, int, int)> on_sequence;
  /// Passed to each sequence's export (ExportOptions::on_progress).
  std::function<void(double, double, double)> on_progress;
};

struct BenchmarkExportSummary {
  int exported = 0;    ///< sequences exported by this call
  int in_folder = 0;   ///< sequences of the set in the folder afterwards
  long frames = 0;     ///< frames written by this call
  double export_wall_s = 0.0;  ///< wall time of the sequence exports [s]
};

/// Exports the selected sequences of `set` into `options.out`/<name>/ as `dve export` does
/// (each appears only when complete), then writes README.md (every sequence in the folder:
/// what it shows, its scenario and keys, its length, light and features) and last
/// manifest.sha256 (the marker, the README and each sequence's manifest). Both are removed
/// first, so an interrupted call leaves a set without them: it does not look complete.
/// Throws DatasetError, before anything is written, for an unknown `only` name, a sequence
/// whose scenario does not load, or an `out` that is not empty and not a set of this name,
/// format and keys.
BenchmarkExportSummary ExportBenchmark(const BenchmarkSetConfig& set,
                                       const BenchmarkExportOptions& options);

}  // namespace dve::dataset
