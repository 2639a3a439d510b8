#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <memory>
#include <string>

#include "estimator/core/estimate.h"
#include "estimator/filter/frame_report.h"
#include "sim/control/attitude_controller.h"
#include "sim/control/flight_reference.h"
#include "sim/control/position_controller.h"
#include "sim/loop/loop_summary.h"
#include "sim/loop/track_audit.h"
#include "sim/physics/truth_state.h"

namespace dve {

/// Writes a run directory:
///   scenario.yaml   the resolved scenario (every default filled in)
///   truth.csv       truth at the control rate: t, p_WB, q_WB (w x y z), v_WB_W, w_WB_B
///   truth.tum       the same poses in TUM format (t x y z qx qy qz qw), readable by evo
///   reference.csv   flights: the reference at the control rate: t, p, v, a, yaw
///   reference.tum   flights: reference poses (level, reference yaw) in TUM format
///   commands.csv    flights: attitude command, MPC input and disturbance, rotor thrusts
///   estimate.csv    estimator-fed flights: the estimate at the control rate: t, p_WB, q_WB
///                   (w x y z), v_WB_W, position and attitude sigmas, status
///   estimate.tum    the estimated poses in TUM format
///   frames.csv      estimator-fed flights: per camera frame, features detected / matched /
///                   gated / used / initialised by modality (visual, depth, multimodal),
///                   tracked, and the mean grey level before and after the camera model
///   report.json     the LoopSummary and what the run was
/// Numbers are printed with fixed formats, so equal runs give byte-identical files.
class RunRecorder {
 public:
  /// Creates `directory` (and parents); throws std::runtime_error naming it when it cannot.
  explicit RunRecorder(const std::string& directory);
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  const std::string& directory() const { return directory_; }
  void WriteText(const std::string& file_name, const std::string& text) const;

  void RecordTruth(const TruthState& truth);
  void RecordFlight(TimeNs t, const FlightReferencePoint& reference,
                    const AttitudeCommand& command, const PositionControllerTrace& trace,
                    const Eigen::VectorXd& rotor_thrusts_N);
  void RecordEstimate(const StateEstimate& estimate);
  /// One camera frame: the filter's report, the mean grey levels [8-bit DN] and the track
  /// audit (sim/loop/track_audit.h).
  void RecordFrame(const filter::FrameReport& report, double mean_grey, double render_mean_grey,
                   const TrackAuditStats& audit);
  /// Flushes every open file, so they can be read while the recorder lives. Throws
  /// std::runtime_error naming the first file that could not be written in full.
  void Flush();
  /// Writes report.json; `variant` names the loop, `wiring` is what it printed at start.
  void WriteReport(const std::string& scenario_name, std::uint64_t seed,
                   const std::string& variant, const LoopSummary& summary) const;

 private:
  struct File;
  File& Open(std::unique_ptr<File>& file, const std::string& name, const char* header);

  std::string directory_;
  std::unique_ptr<File> truth_csv_, truth_tum_, reference_csv_, reference_tum_, commands_csv_, estimate_csv_,
      estimate_tum_, frames_csv_;
};

}  // namespace dve
