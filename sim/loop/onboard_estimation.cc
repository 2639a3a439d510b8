#include "sim/loop/onboard_estimation.h"

#include <sstream>

#include "sim/loop/wall_time.h"

namespace dve {
namespace {

EstimatorConfig WithModelExtrinsics(EstimatorConfig config, const OnboardSensors& sensors) {
  config.filter.extrinsics = sensors.Mounting();
  return config;
}

}  // namespace

OnboardEstimation::OnboardEstimation(const Scenario& scenario, Plant& plant, SensorTaps taps)
    : plant_(plant),
      sensors_(scenario, plant),
      feedback_(WithModelExtrinsics(scenario.estimator, sensors_)),
      imu_schedule_("imu", scenario.rates.imu_period_ns()),
      camera_schedule_("camera", scenario.rates.camera_period_ns()),
      taps_(std::move(taps)) {
  feedback_.Start(plant.Truth());
}

void OnboardEstimation::SenseAt(TimeNs t, LoopTiming& timing, LoopSummary& summary,
                                RunRecorder* recorder) {
  // A frame stamped between the last tick and this one goes before this tick's IMU sample,
  // one stamped at this tick after it.
  const auto deliver_pending_up_to = [&](TimeNs latest) {
    if (!pending_ || pending_->frame.t > latest) return;
    Deliver(*pending_, timing, summary, recorder);
    pending_.reset();
  };
  deliver_pending_up_to(t - 1);
  if (imu_schedule_.FiresAt(t)) {
    WallClock::time_point start = WallClock::now();
    const ImuReading reading = sensors_.SampleImu();
    timing.sensors_s += SecondsSince(start);
    start = WallClock::now();
    feedback_.AddImu(reading.sample);
    timing.filter_s += SecondsSince(start);
    if (taps_.imu) taps_.imu(reading, plant_.Truth());
    ++summary.imu_samples;
  }
  deliver_pending_up_to(t);  // (Scenario::Validate keeps a stamp before the next capture)
  if (!camera_schedule_.FiresAt(t)) return;
  double render_s = 0.0, models_s = 0.0;
  std::optional<RgbdFrame> frame = sensors_.CaptureRgbd(&render_s, &models_s);
  timing.render_s += render_s;
  timing.sensors_s += models_s;
  if (!frame) return;  // dropped (sensors.camera_timing.drop_probability)
  CapturedFrame captured{std::move(*frame), sensors_.CameraPose()};
  if (captured.frame.t <= t) {
    Deliver(captured, timing, summary, recorder);
  } else {
    pending_ = std::move(captured);
  }
}

void OnboardEstimation::Deliver(const CapturedFrame& captured, LoopTiming& timing,
                                LoopSummary& summary, RunRecorder* recorder) {
  const RgbdFrame& frame = captured.frame;
  double front_end_s = 0.0, filter_s = 0.0;
  FrameRecord record;
  record.update = feedback_.AddRgbd(frame, &front_end_s, &filter_s);
  record.mean_grey = sensors_.last_mean_grey();
  record.render_mean_grey = sensors_.last_render_mean_grey();
  record.audit = track_audit_.Update(estimator().TrackedFeatures(), frame.intrinsics,
                                     sensors_.last_true_depth(), captured.X_WC);
  timing.front_end_s += front_end_s;
  timing.filter_s += filter_s;
  ++summary.camera_frames;
  frames_.push_back(record);
  if (taps_.camera) taps_.camera(frame, record, feedback_.last_detections());
  if (frame_observer_) frame_observer_(frame, feedback_.last_detections(), estimator());
  if (depth_observer_) depth_observer_(ObserveDepthOf(captured));
  if (recorder) {
    recorder->RecordFrame(record.update.frame, record.mean_grey, record.render_mean_grey,
                          record.audit);
  }
}

double OnboardEstimation::PositionError(const TruthState& truth) const {
  return (feedback_.Current().p_WB - truth.p_WB).norm();
}

void OnboardEstimation::Record(const TruthState& truth, LoopSummary& summary,
                               RunRecorder* recorder) const {
  summary.max_position_error_m = std::max(summary.max_position_error_m, PositionError(truth));
  if (recorder) recorder->RecordEstimate(feedback_.Current());
}

void OnboardEstimation::Summarise(LoopSummary& summary) const {
  const filter::Divergence& d = estimator().divergence();
  summary.diverged = d.diverged;
  summary.divergence_t_s = d.diverged ? ToSeconds(d.t) : 0.0;
  summary.divergence_reason = d.reason;
}

DepthObservation OnboardEstimation::ObserveDepthOf(const CapturedFrame& captured) const {
  const TruthState& truth = plant_.Truth();
  const StateEstimate estimate = feedback_.Current();
  const Eigen::Isometry3d X_WB_true = Eigen::Translation3d(truth.p_WB) * truth.q_WB;
  const Eigen::Isometry3d X_WB_estimate = Eigen::Translation3d(estimate.p_WB) * estimate.q_WB;
  const Eigen::Isometry3d X_BC = X_WB_true.inverse() * sensors_.CameraPose();  // rigid
  DepthObservation o;
  o.t = captured.frame.t;
  o.intrinsics = captured.frame.intrinsics;
  o.depth_m = captured.frame.depth;
  o.true_depth_m = sensors_.last_true_depth();
  o.X_WC_true = captured.X_WC;
  o.X_WC_estimate = X_WB_estimate * X_BC;
  o.estimate_diverged = estimator().divergence().diverged;
  return o;
}

std::string OnboardEstimation::Wiring(const Scenario& scenario) const {
  const RatesConfig& r = scenario.rates;
  const FilterExtrinsicsConfig& e = config().filter.extrinsics;
  std::ostringstream out;
  out << "  2. sensors    " << r.imu_hz << " Hz  IMU model at site 'imu' (stream 'imu') -> "
      << "Estimator::AddImu\n"
      << "               " << r.camera_hz << " Hz  render '" << scenario.render.camera << "' "
      << scenario.render.width_px << "x" << scenario.render.height_px
      << (scenario.render.shadows ? " (shadows)" : "") << " -> low-light camera "
      << "(illuminance scale " << scenario.sensors.camera.illuminance_scale
      << ", stream 'camera') + D435 depth (stream 'depth') -> front end (gamma "
      << config().features.selection.gamma << ") -> EKF\n"
      << "               estimator W = plant W at t = 0 (started from the true state); "
      << "extrinsics from the model: p_IC " << e.p_IC_m.transpose() << " m, rpy_IC "
      << e.rpy_IC_deg.transpose() << " deg\n";
  return out.str();
}

}  // namespace dve
