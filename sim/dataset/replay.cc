#include "sim/dataset/replay.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include "estimator/core/so3.h"
#include "sim/dataset/export_scenario.h"
#include "sim/dataset/text_table.h"
#include "sim/loop/estimate_feedback.h"
#include "sim/loop/loop_timing.h"
#include "sim/loop/pass_criteria.h"
#include "sim/loop/run_recorder.h"
#include "sim/loop/wall_time.h"
#include "sim/output/atomic_file.h"
#include "sim/render/depth_image.h"
#include "sim/render/renderer.h"
#include "sim/run/run_output.h"
#include "sim/scenario/kalibr_calibration.h"
#include "sim/scenario/scenario_yaml.h"

namespace dve::dataset {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kVariant = "replay";

Eigen::Vector3d Degrees(const Eigen::Vector3d& rad) { return rad * (180.0 / M_PI); }

// The estimator's extrinsics from Kalibr's T_cam_imu, with B = I (as in EuRoC).
FilterExtrinsicsConfig ExtrinsicsFrom(const KalibrCamera& camera) {
  const Eigen::Isometry3d X_IC = camera.X_CI.inverse();
  FilterExtrinsicsConfig e;
  e.p_IC_m = X_IC.translation();
  e.rpy_IC_deg = Degrees(so3::ToRollPitchYaw(Eigen::Quaterniond(X_IC.linear())));
  e.p_IB_m.setZero();
  e.rpy_IB_deg.setZero();
  return e;
}

nlohmann::json ReadJson(const std::filesystem::path& path) {
  std::ifstream file(path);
  try {
    return nlohmann::json::parse(file);
  } catch (const nlohmann::json::exception& e) {
    throw DatasetError(path.string() + ": not a dve export record: " + e.what());
  }
}

Eigen::Vector3d Vector3(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

TruthState StartFromExport(const nlohmann::json& start, TimeNs offset_ns) {
  TruthState s;
  s.t = start.at("t_ns").get<TimeNs>() - offset_ns;
  s.p_WB = Vector3(start.at("p_WB_m"));
  const nlohmann::json& q = start.at("q_WB_wxyz");
  s.q_WB = Eigen::Quaterniond(q.at(0).get<double>(), q.at(1).get<double>(),
                              q.at(2).get<double>(), q.at(3).get<double>());
  s.v_WB_W = Vector3(start.at("v_WB_W_m_s"));
  return s;
}

// The first ground-truth pose; without a recorded velocity, the difference to the second.
TruthState StartFromGroundTruth(const DatasetReader& reader) {
  const std::vector<GroundTruthSample>& gt = reader.ground_truth();
  TruthState s;
  s.t = gt[0].t;
  s.p_WB = gt[0].p_WB;
  s.q_WB = gt[0].q_WB;
  s.v_WB_W = gt[0].v_WB_W;
  if (!reader.ground_truth_has_velocity() && gt.size() > 1) {
    s.v_WB_W = (gt[1].p_WB - gt[0].p_WB) / ToSeconds(gt[1].t - gt[0].t);
  }
  return s;
}

// The scene's mean grey per frame stamp from an export's frames.csv (NaN where unknown).
std::map<TimeNs, double> SceneGreyByStamp(const std::filesystem::path& dir) {
  std::map<TimeNs, double> grey;
  if (!std::filesystem::exists(dir / kFrameMetadataFile)) return grey;
  TableReader table(dir / kFrameMetadataFile, kFrameMetadataFile, ',');
  while (table.Next()) {
    if (table.Text(0) == "t_ns") continue;  // the header
    table.ExpectColumns(11);
    grey[table.Nanoseconds(0)] = table.Real(2);
  }
  return grey;
}

}  // namespace

ReplaySetup LoadReplaySetup(const std::filesystem::path& dataset, const DatasetReader& reader,
                            const std::string& calib_path) {
  const std::filesystem::path dir =
      std::filesystem::is_directory(dataset) ? dataset : dataset.parent_path();
  ReplaySetup setup;
  const bool from_export = std::filesystem::exists(dir / kScenarioFile);
  if (from_export) {
    setup.scenario = LoadScenarioFile((dir / kScenarioFile).string());
    setup.intrinsics = IntrinsicsFor(setup.scenario.render);
    setup.description = "estimator, rates and criteria from " + (dir / kScenarioFile).string();
  } else {
    std::string name = dir.filename().string();
    for (char& c : name) {  // a scenario name: lower case letters, digits and '_'
      c = std::isalnum(static_cast<unsigned char>(c))
              ? static_cast<char>(std::tolower(static_cast<unsigned char>(c)))
              : '_';
    }
    setup.scenario.name = "replay_" + name;
    setup.description = "estimator defaults";
    if (std::filesystem::exists(dir / kKalibrImuFile)) {
      const KalibrImu imu = ReadKalibrImu((dir / kKalibrImuFile).string());
      FilterImuNoiseConfig& noise = setup.scenario.estimator.filter.imu_noise;
      noise.gyro_noise_density = imu.noise.gyro_noise_density;
      noise.gyro_bias_random_walk = imu.noise.gyro_bias_random_walk;
      noise.accel_noise_density = imu.noise.accel_noise_density;
      noise.accel_bias_random_walk = imu.noise.accel_bias_random_walk;
      setup.description += ", IMU noise from " + (dir / kKalibrImuFile).string();
    }
  }
  const std::string camchain = !calib_path.empty() ? calib_path
                               : from_export      ? std::string()
                                                  : (dir / kCamchainFile).string();
  if (!camchain.empty()) {
    const KalibrCamera camera = ReadKalibrCamchain(camchain);
    setup.intrinsics = camera.intrinsics;
    setup.scenario.estimator.filter.extrinsics = ExtrinsicsFrom(camera);
    setup.scenario.render.width_px = camera.intrinsics.width_px;
    setup.scenario.render.height_px = camera.intrinsics.height_px;
    setup.description += "; intrinsics and T_cam_imu from " + camchain;
  }
  // No controller and no maps here: only the estimator's criteria apply.
  PassCriteriaConfig& criteria = setup.scenario.pass_criteria;
  criteria.tracking_rms_max_m = criteria.tracking_error_max_m = 0.0;
  criteria.tilt_within_limits = false;
  criteria.map_accuracy_p90_max_m = 0.0;

  setup.scene_mean_grey_dn = SceneGreyByStamp(dir);
  setup.exact_depths = ReadExactDepths(dir);
  if (std::filesystem::exists(dir / kProvenanceFile)) {
    const nlohmann::json provenance = ReadJson(dir / kProvenanceFile);
    try {
      setup.time_offset_ns = provenance.at("time_offset_ns").get<TimeNs>();
      setup.start = StartFromExport(provenance.at("start"), setup.time_offset_ns);
    } catch (const nlohmann::json::exception& e) {
      throw DatasetError((dir / kProvenanceFile).string() + ": " + e.what());
    }
    setup.description += "; started at the run's start state (" + std::string(kProvenanceFile) +
                         ")";
  } else if (!reader.ground_truth().empty()) {
    setup.start = StartFromGroundTruth(reader);
    setup.description += "; started at the first ground-truth pose";
  } else {
    setup.description += "; no ground truth: the estimator initialises itself at rest";
  }
  return setup;
}

RunResult Replay(DatasetReader& reader, const ReplaySetup& setup, const std::string& out_dir) {
  cv::setNumThreads(1);  // determinism, as in a run
  const Scenario& scenario = setup.scenario;
  const TimeNs offset = setup.time_offset_ns;
  RunRecorder recorder(out_dir);
  recorder.WriteText("scenario.yaml", ScenarioToYaml(scenario));
  EstimateFeedback feedback(scenario.estimator);
  if (setup.start) feedback.Start(*setup.start);

  const std::vector<ImuSample>& imu = reader.imu();
  const std::vector<TimeNs>& frame_times = reader.frame_times();
  if (imu.empty()) throw DatasetError("the dataset has no IMU samples");
  // The data's span on the run clock; a divergence ends it early.
  TimeNs first = imu.front().t - offset, end = imu.back().t - offset;
  if (!frame_times.empty()) {
    first = std::min(first, frame_times.front() - offset);
    end = std::max(end, frame_times.back() - offset);
  }

  LoopSummary s;
  LoopTiming timing;   // front end and filter, as a run splits them
  double load_s = 0.0;  // reading and decoding the frames [s]
  std::vector<FrameRecord> frames;
  // The loop records at every multiple of the control period: the first one at or after the
  // data's start (integer division truncates toward zero, which rounds a negative up).
  const TimeNs period = scenario.rates.control_period_ns();
  TimeNs tick = (first >= 0 ? (first + period - 1) / period : first / period) * period;
  std::size_t i = 0, j = 0;
  while (true) {
    const TimeNs imu_t = i < imu.size() ? imu[i].t - offset : std::numeric_limits<TimeNs>::max();
    const TimeNs frame_t =
        j < frame_times.size() ? frame_times[j] - offset : std::numeric_limits<TimeNs>::max();
    const TimeNs next = std::min(imu_t, frame_t);
    if (next <= end && next <= tick) {
      if (imu_t <= frame_t) {  // an IMU sample first, as the loop senses them in one tick
        ImuSample sample = imu[i++];
        sample.t -= offset;
        const WallClock::time_point imu_start = WallClock::now();
        feedback.AddImu(sample);
        timing.filter_s += SecondsSince(imu_start);
        ++s.imu_samples;
      } else {
        const WallClock::time_point load_start = WallClock::now();
        RgbdFrame frame = reader.LoadFrame(j++, setup.intrinsics);
        load_s += SecondsSince(load_start);
        const auto exact = setup.exact_depths.find(frame.t);
        if (exact != setup.exact_depths.end()) RestoreExactDepths(exact->second, frame.depth);
        frame.t -= offset;
        double front_end_s = 0.0, filter_s = 0.0;
        FrameRecord record;
        record.update = feedback.AddRgbd(frame, &front_end_s, &filter_s);
        timing.front_end_s += front_end_s;
        timing.filter_s += filter_s;
        record.mean_grey = MeanGrey(frame.color);
        const auto grey = setup.scene_mean_grey_dn.find(frame.t + offset);
        record.render_mean_grey = grey != setup.scene_mean_grey_dn.end() ? grey->second : kNaN;
        recorder.RecordFrame(record.update.frame, record.mean_grey, record.render_mean_grey,
                             record.audit);
        frames.push_back(record);
        ++s.camera_frames;
      }
      // A diverged estimator stops the run after the rest of this instant, as in the loop.
      if (!s.diverged && feedback.estimator().divergence().diverged) {
        s.diverged = true;
        end = next;
      }
      continue;
    }
    if (tick > end) break;
    recorder.RecordEstimate(feedback.Current());
    ++s.samples;
    s.simulated_s = ToSeconds(tick);
    tick += period;
  }

  // The ground truth up to where the replay ended, and the distance it covers.
  const std::vector<GroundTruthSample>& gt = reader.ground_truth();
  for (std::size_t k = 0; k < gt.size() && gt[k].t - offset <= end; ++k) {
    TruthState truth;
    truth.t = gt[k].t - offset;
    truth.p_WB = gt[k].p_WB;
    truth.q_WB = gt[k].q_WB;
    truth.v_WB_W = gt[k].v_WB_W;
    recorder.RecordTruth(truth);
    if (k > 0) s.path_length_m += (gt[k].p_WB - gt[k - 1].p_WB).norm();
  }
  const filter::Divergence& divergence = feedback.estimator().divergence();
  if (s.diverged) {
    s.divergence_t_s = ToSeconds(divergence.t);
    s.divergence_reason = divergence.reason;
    s.stop = EarlyStop::kDiverged;
    s.stop_t_s = ToSeconds(end);
    s.stop_reason = divergence.reason;
  }
  recorder.WriteReport(scenario.name, scenario.seed, kVariant, s);
  recorder.Flush();

  RunResult result;
  result.scenario = scenario.name;
  result.seed = scenario.seed;
  result.variant = kVariant;
  result.end_t_s = s.simulated_s;
  result.duration_s = s.simulated_s;
  RunMetrics& m = result.metrics;
  m.distance_travelled_m = s.path_length_m;
  m.tracking_rms_m = m.ate_rmse_m = m.ate_unaligned_rmse_m = m.final_drift_percent = kNaN;
  m.max_position_error_m = m.track_audit_off_share = kNaN;
  m.map_accuracy_p90_m = m.map_completeness_p90_m = kNaN;
  std::optional<RunScore> score;
  if (!gt.empty()) {
    try {
      score = ScoreRun(out_dir);
    } catch (const std::invalid_argument&) {
      // Fewer than 3 poses matched: the estimator criteria fail with "no estimate".
    }
  }
  result.criteria = CheckPassCriteria(scenario, s, score ? &score->criteria : nullptr);
  result.outcome = s.diverged ? RunOutcome::kDiverged : RunOutcome::kPass;
  for (const CriterionResult& c : result.criteria) {
    if (!c.passed && !s.diverged) {
      result.outcome = RunOutcome::kCriteriaMissed;
      result.reason += (result.reason.empty() ? "" : ", ") + c.name + " " + c.measured;
    }
  }
  if (s.diverged) result.reason = s.stop_reason;
  RunDiagnostics& d = result.diagnostics;
  d.summary = s;
  d.timing = timing;
  d.frame_load_s = load_s;
  if (score) {
    d.has_estimate = true;
    d.ate_rmse_m = m.ate_rmse_m = score->posyaw.ate.translation_m.rmse;
    d.ate_unaligned_rmse_m = m.ate_unaligned_rmse_m = score->none.ate.translation_m.rmse;
    d.final_drift_percent = m.final_drift_percent = score->posyaw.drift.final_error_percent;
    WriteRunOutput(RunOutputSource{scenario, kVariant, s, false, frames}, *score, result,
                   out_dir);
  }
  WriteFileAtomically(out_dir + "/result.json", RunResultToJson(result));
  return result;
}

}  // namespace dve::dataset
