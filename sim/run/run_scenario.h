#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/loop/closed_loop.h"
#include "sim/run/run_result.h"
#include "sim/scenario/scenario_config.h"

namespace dve {

/// Where a run is, for progress displays.
struct RunProgress {
  double simulated_s = 0.0;  ///< simulated time so far [s]
  double duration_s = 0.0;   ///< the scenario's duration [s]
  double wall_s = 0.0;       ///< wall time so far [s]
};

struct RunOptions {
  /// The run directory (created with its parents). It receives the recorder's files, the
  /// scenario as it ran (scenario.yaml), the estimator run's metrics, figures and report, and
  /// last result.json, written atomically: a run directory without it did not finish.
  std::string out_dir;
  /// The keys set from outside the scenario file ("key=value"), recorded in the result.
  std::vector<std::string> overrides;
  /// Called once the loop is built, before it runs (`dve run` prints the wiring).
  std::function<void(const ClosedLoop&)> on_start;
  /// Called with every camera frame of an estimator run (`dve run --video`).
  ClosedLoop::FrameObserver frame_observer;
  /// Called once per simulated second and at the end.
  std::function<void(const RunProgress&)> on_progress;
};

/// Runs a scenario through the closed loop, to its duration or until it diverges, is lost or
/// crashes (scenario key `outcome`), scores it up to that moment against its pass criteria,
/// writes its run directory and returns its result. Bad configuration, unreadable models and
/// EGL failures throw (nothing is returned then); every way a run can end is an outcome.
RunResult RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace dve
