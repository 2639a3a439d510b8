#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "sim/dataset/dataset.h"
#include "sim/scenario/scenario_config.h"

namespace dve::dataset {

/// Files every export holds beside its format's own (README "Datasets").
inline constexpr const char* kCamchainFile = "kalibr_camchain.yaml";
inline constexpr const char* kKalibrImuFile = "kalibr_imu.yaml";
inline constexpr const char* kFrameMetadataFile = "frames.csv";
/// What made the dataset (format, scenario, seed, clock offset, start state), for replay.
inline constexpr const char* kProvenanceFile = "dve_export.json";
/// The resolved scenario that ran, estimator extrinsics from the vehicle model included.
inline constexpr const char* kScenarioFile = "dve_scenario.yaml";

struct ExportOptions {
  Format format = Format::kEuroc;
  std::filesystem::path out;  ///< the dataset folder; it appears only when complete
  /// Called once per simulated second and at the end: simulated [s], duration [s], wall [s].
  std::function<void(double, double, double)> on_progress;
};

struct ExportSummary {
  long imu_samples = 0;
  long frames = 0;
  long ground_truth_samples = 0;
  int files = 0;             ///< files in the manifest
  double simulated_s = 0.0;  ///< how far the run went [s]
  double wall_s = 0.0;       ///< wall time of the whole export [s]
  std::string stop_reason;   ///< why the run stopped early (estimator runs); empty otherwise
};

/// Runs the scenario as `dve run` does (the same loop, sensors, noise and seed) and writes
/// what its onboard sensors produced, with the truth of B at every IMU sample, as a dataset in
/// `options.format`: the format's files, kalibr_camchain.yaml, kalibr_imu.yaml, frames.csv
/// (per frame: light, dark pixels, features by modality), dve_scenario.yaml, dve_export.json,
/// and last manifest.sha256. Everything goes to `<out>.partial` and is renamed to `out` when
/// complete. With control.feedback: estimate the estimator runs as in `dve run` (and its
/// estimate flies a flight); otherwise the sensors run without one (ClosedLoop::ForRecording),
/// and a flight flies on its true state. Throws DatasetError for a file that cannot be
/// written; nothing is left at `out` then.
ExportSummary ExportScenario(const Scenario& scenario, const ExportOptions& options);

}  // namespace dve::dataset
