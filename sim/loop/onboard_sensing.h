#pragma once

#include <string>

#include "estimator/feature_front_end.h"
#include "sim/loop/onboard_sensors.h"
#include "sim/loop/sensor_stage.h"

namespace dve {

/// Stage 2 where no estimator runs: the onboard sensors fire on the schedules and with the
/// noise streams of OnboardEstimation, into the taps alone. What a dataset records on a
/// truth-fed flight, whose motion cannot then depend on the estimator under test. The front
/// end still detects every frame's features, for the frame record's counts by modality (what
/// an estimator could see); nothing tracks or uses them.
class OnboardSensing : public SensorStage {
 public:
  /// Mounts the sensors on `plant` (which must outlive this) and reads their mounting at the
  /// plant's present pose.
  OnboardSensing(const Scenario& scenario, Plant& plant, SensorTaps taps);

  const FilterExtrinsicsConfig& mounting() const override { return mounting_; }
  void SenseAt(TimeNs t, LoopTiming& timing, LoopSummary& summary,
               RunRecorder* recorder) override;
  std::string Wiring(const Scenario& scenario) const override;

 private:
  const Plant& plant_;
  OnboardSensors sensors_;
  FilterExtrinsicsConfig mounting_;
  FeatureFrontEnd front_end_;
  Schedule imu_schedule_;
  Schedule camera_schedule_;
  SensorTaps taps_;
};

}  // namespace dve
