#include "sim/dataset/export_scenario.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <memory>

#include "estimator/core/so3.h"
#include "sim/dataset/dataset_files.h"
#include "sim/dataset/dataset_writer.h"
#include "sim/dataset/exact_depth.h"
#include "sim/dataset/manifest.h"
#include "sim/loop/closed_loop.h"
#include "sim/loop/wall_time.h"
#include "sim/output/atomic_file.h"
#include "sim/render/renderer.h"
#include "sim/scenario/kalibr_calibration.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/world/room_generator.h"

namespace dve::dataset {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

Eigen::Isometry3d Pose(const Eigen::Vector3d& p, const Eigen::Vector3d& rpy_deg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = so3::FromRollPitchYaw(rpy_deg.x() * kDegToRad, rpy_deg.y() * kDegToRad,
                                     rpy_deg.z() * kDegToRad)
                   .toRotationMatrix();
  X.translation() = p;
  return X;
}

// The rig as the loop mounted it: the estimator's extrinsics are the vehicle model's.
Calibration RigOf(const Scenario& ran) {
  const FilterExtrinsicsConfig& e = ran.estimator.filter.extrinsics;
  const Eigen::Isometry3d X_IC = Pose(e.p_IC_m, e.rpy_IC_deg);
  const Eigen::Isometry3d X_IB = Pose(e.p_IB_m, e.rpy_IB_deg);
  Calibration c;
  c.intrinsics = IntrinsicsFor(ran.render);
  c.X_BI = X_IB.inverse();
  c.X_BC = c.X_BI * X_IC;
  c.imu = ran.sensors.imu;
  c.imu_hz = ran.rates.imu_hz;
  c.camera_hz = ran.rates.camera_hz;
  return c;
}

// Share of pixels whose grey level is at or below the dark-noise level I_DN: they hold no
// more than the camera's own noise.
double DarkPixelShare(const cv::Mat& bgr, double dark_noise_dn) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  const int dark = cv::countNonZero(grey <= dark_noise_dn);
  return static_cast<double>(dark) / static_cast<double>(grey.total());
}

std::string FrameMetadataRow(TimeNs t, double light_scale, const FrameRecord& record,
                             double dark_share) {
  const filter::FrameReport& f = record.update.frame;
  char row[256];
  std::snprintf(row, sizeof row, "%lld,%.6g,%.4f,%.4f,%.5f,%d,%d,%d,%d,%d,%d",
                static_cast<long long>(t), light_scale, record.render_mean_grey,
                record.mean_grey, dark_share, f.detected.counts[0], f.detected.counts[1],
                f.detected.counts[2], f.used.counts[0], f.used.counts[1], f.used.counts[2]);
  return row;
}

nlohmann::ordered_json Vector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

ExportSummary ExportScenario(const Scenario& scenario, const ExportOptions& options) {
  const auto start = WallClock::now();
  StagedDirectory out(options.out, kManifestFile);
  const std::filesystem::path& dir = out.staging();
  const std::unique_ptr<DatasetWriter> writer = MakeWriter(options.format, dir);
  TextWriter metadata(dir / kFrameMetadataFile);
  TextWriter exact_depth(dir / kExactDepthFile);
  exact_depth.Line("# t_ns,row,col,depth_m: depths the format's 16-bit images do not hold exactly");
  const double depth_units_per_metre =
      options.format == Format::kTum ? kTumDepthUnitsPerMetre : 1000.0;
  metadata.Line("t_ns,light_scale,scene_mean_grey_dn,image_mean_grey_dn,dark_pixel_share,"
                "detected_visual,detected_depth,detected_multimodal,used_visual,used_depth,"
                "used_multimodal");
  const double light_scale =
      scenario.world.lighting.light_scale * scenario.sensors.camera.illuminance_scale;
  const double dark_noise_dn = scenario.estimator.features.brand.dark_noise_intensity;

  ExportSummary summary;
  GroundTruthSample start_state;
  SensorTaps taps;
  taps.imu = [&](const ImuReading& reading, const TruthState& truth) {
    ImuSample sample = reading.sample;
    sample.t += kExportTimeOffsetNs;
    writer->AddImu(sample);
    GroundTruthSample g;
    g.t = truth.t + kExportTimeOffsetNs;
    g.p_WB = truth.p_WB;
    g.q_WB = truth.q_WB;
    g.v_WB_W = truth.v_WB_W;
    g.gyro_bias_I = reading.gyro_bias_I;
    g.accel_bias_I = reading.accel_bias_I;
    if (summary.ground_truth_samples == 0) start_state = g;
    writer->AddGroundTruth(g);
    ++summary.imu_samples;
    ++summary.ground_truth_samples;
  };
  taps.camera = [&](const RgbdFrame& frame, const FrameRecord& record, const FeatureList&) {
    RgbdFrame stamped = frame;
    stamped.t += kExportTimeOffsetNs;
    writer->AddFrame(stamped);
    for (const ExactDepth& d : DepthsNotHeldByUnits(frame.depth, depth_units_per_metre)) {
      exact_depth.Line(ExactDepthRow(stamped.t, d));
    }
    metadata.Line(FrameMetadataRow(stamped.t, light_scale, record,
                                   DarkPixelShare(frame.color, dark_noise_dn)));
    ++summary.frames;
  };

  cv::setNumThreads(1);  // determinism, as in a run
  const Scenario generated = WithGeneratedRoom(scenario, dir.string());
  const std::unique_ptr<ClosedLoop> loop = ClosedLoop::ForRecording(generated, nullptr, taps);
  const TimeNs end_ns = SecondsToNs(scenario.duration_s);
  TimeNs next_progress_ns = kNsPerSecond;
  while (loop->now_ns() < end_ns && !loop->stopped()) {
    loop->Step();
    if (options.on_progress && loop->now_ns() >= next_progress_ns) {
      options.on_progress(ToSeconds(loop->now_ns()), scenario.duration_s, SecondsSince(start));
      next_progress_ns += kNsPerSecond;
    }
  }
  summary.simulated_s = ToSeconds(loop->now_ns());
  if (loop->stopped()) summary.stop_reason = loop->summary().stop_reason;

  const Scenario& ran = loop->scenario();
  const Calibration rig = RigOf(ran);
  writer->Finish(rig);
  metadata.Close();
  exact_depth.Close();
  KalibrCamera camera;
  camera.intrinsics = rig.intrinsics;
  camera.X_CI = rig.X_BC.inverse() * rig.X_BI;
  WriteText(dir / kCamchainFile, KalibrCamchainYaml(camera));
  KalibrImu imu;
  imu.noise = rig.imu;
  imu.update_rate_hz = rig.imu_hz;
  WriteText(dir / kKalibrImuFile, KalibrImuYaml(imu));
  WriteText(dir / kScenarioFile, ScenarioToYaml(AsRecorded(ran, scenario)));

  nlohmann::ordered_json provenance;
  provenance["schema"] = "dve.dataset_export";
  provenance["version"] = 1;
  provenance["format"] = FormatName(options.format);
  provenance["scenario"] = scenario.name;
  provenance["seed"] = scenario.seed;
  // How the data was made: with the estimator under test in the loop, or the sensors alone.
  provenance["variant"] = loop->variant();
  provenance["time_offset_ns"] = kExportTimeOffsetNs;
  provenance["imu_samples"] = summary.imu_samples;
  provenance["frames"] = summary.frames;
  provenance["ground_truth_samples"] = summary.ground_truth_samples;
  provenance["end_t_s"] = summary.simulated_s;
  provenance["stop_reason"] = summary.stop_reason;
  // Where the estimator of the run started: the true state at t = 0.
  provenance["start"] = {{"t_ns", start_state.t},
                         {"p_WB_m", Vector(start_state.p_WB)},
                         {"q_WB_wxyz", {start_state.q_WB.w(), start_state.q_WB.x(),
                                        start_state.q_WB.y(), start_state.q_WB.z()}},
                         {"v_WB_W_m_s", Vector(start_state.v_WB_W)}};
  WriteText(dir / kProvenanceFile, provenance.dump(2));
  summary.files = WriteManifest(dir);
  out.Commit();
  summary.wall_s = SecondsSince(start);
  return summary;
}

}  // namespace dve::dataset
