#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "sim/dataset/dataset_reader.h"
#include "sim/dataset/exact_depth.h"
#include "sim/physics/truth_state.h"
#include "sim/run/run_result.h"
#include "sim/scenario/scenario_config.h"

namespace dve::dataset {

/// What a replay runs with, resolved from the dataset and the command line.
struct ReplaySetup {
  /// The estimator's configuration, the rate of the recorded estimate (rates.control_hz) and
  /// the pass criteria: the dataset's dve_scenario.yaml when it has one (a dve export), else
  /// the defaults with the calibration's extrinsics and IMU noise. A replay checks only the
  /// estimator's criteria (no controller, no maps).
  Scenario scenario;
  CameraIntrinsics intrinsics;  ///< of the frames
  /// Dataset clock minus run clock [ns] (dve_export.json's time_offset_ns; 0 for other data),
  /// so an export replays on the clock of the run that made it.
  TimeNs time_offset_ns = 0;
  /// Where the filter starts (run clock): dve_export.json's start, else the first ground-truth
  /// pose; none without ground truth, and the estimator initialises itself at rest.
  std::optional<TruthState> start;
  /// The scene's mean grey per frame (dataset clock) from an export's frames.csv [8-bit DN];
  /// empty for other data.
  std::map<TimeNs, double> scene_mean_grey_dn;
  /// Depths to restore per frame (dataset clock): an export's dve_exact_depth.csv.
  std::map<TimeNs, std::vector<ExactDepth>> exact_depths;
  std::string description;  ///< where each part came from, for people
};

/// Resolves the setup of `reader`'s dataset at `dataset` (a folder; for a bag file, its
/// folder holds the side files). `calib_path`, when not empty, is a Kalibr camchain whose
/// intrinsics and T_cam_imu replace the dataset's. Throws DatasetError, CalibrationError or
/// ScenarioError naming the file.
ReplaySetup LoadReplaySetup(const std::filesystem::path& dataset, const DatasetReader& reader,
                            const std::string& calib_path);

/// Runs the estimator open-loop on the dataset: IMU samples and frames in stamp order (an IMU
/// sample before a frame of the same stamp, as the loop senses them), the estimate recorded at
/// every multiple of the control period as the loop records it, until the data ends or the
/// estimator diverges. Writes the run directory `out_dir` as RunScenario does (scenario.yaml,
/// truth and estimate files, frames.csv, report.json; with ground truth metrics.json, figures
/// and report.html; result.json last) and returns the result, scored against the ground truth
/// when the dataset has one.
RunResult Replay(DatasetReader& reader, const ReplaySetup& setup, const std::string& out_dir);

}  // namespace dve::dataset
