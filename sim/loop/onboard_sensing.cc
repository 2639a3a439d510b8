#include "sim/loop/onboard_sensing.h"

#include <optional>
#include <sstream>

#include "sim/loop/wall_time.h"

namespace dve {

OnboardSensing::OnboardSensing(const Scenario& scenario, Plant& plant, SensorTaps taps)
    : plant_(plant),
      sensors_(scenario, plant),
      mounting_(sensors_.Mounting()),
      front_end_(scenario.estimator.features),
      imu_schedule_("imu", scenario.rates.imu_period_ns()),
      camera_schedule_("camera", scenario.rates.camera_period_ns()),
      taps_(std::move(taps)) {}

void OnboardSensing::SenseAt(TimeNs t, LoopTiming& timing, LoopSummary& summary,
                             RunRecorder* recorder) {
  if (imu_schedule_.FiresAt(t)) {
    const WallClock::time_point start = WallClock::now();
    const ImuReading reading = sensors_.SampleImu();
    timing.sensors_s += SecondsSince(start);
    if (taps_.imu) taps_.imu(reading, plant_.Truth());
    ++summary.imu_samples;
  }
  if (!camera_schedule_.FiresAt(t)) return;
  double render_s = 0.0, models_s = 0.0;
  const std::optional<RgbdFrame> captured = sensors_.CaptureRgbd(&render_s, &models_s);
  timing.render_s += render_s;
  timing.sensors_s += models_s;
  // A dropped frame is absent from the record too; a late stamp is kept as it is (a dataset's
  // streams are files of their own, so nothing needs them interleaved).
  if (!captured) return;
  const RgbdFrame& frame = *captured;
  const WallClock::time_point start = WallClock::now();
  const FeatureList detections = front_end_.Detect(frame);
  timing.front_end_s += SecondsSince(start);
  FrameRecord record;
  record.update.frame.t = frame.t;
  for (const Feature& feature : detections) ++record.update.frame.detected[feature.modality];
  record.mean_grey = sensors_.last_mean_grey();
  record.render_mean_grey = sensors_.last_render_mean_grey();
  ++summary.camera_frames;
  if (taps_.camera) taps_.camera(frame, record, detections);
  if (recorder) {
    recorder->RecordFrame(record.update.frame, record.mean_grey, record.render_mean_grey,
                          record.audit);
  }
}

std::string OnboardSensing::Wiring(const Scenario& scenario) const {
  const RatesConfig& r = scenario.rates;
  std::ostringstream out;
  out << "  2. sensors    " << r.imu_hz << " Hz  IMU model at site 'imu' (stream 'imu') -> taps\n"
      << "               " << r.camera_hz << " Hz  render '" << scenario.render.camera << "' "
      << scenario.render.width_px << "x" << scenario.render.height_px
      << (scenario.render.shadows ? " (shadows)" : "") << " -> low-light camera "
      << "(illuminance scale " << scenario.sensors.camera.illuminance_scale
      << ", stream 'camera') + D435 depth (stream 'depth') -> taps; front end detects "
      << "(counts only), no estimator\n";
  return out.str();
}

}  // namespace dve
