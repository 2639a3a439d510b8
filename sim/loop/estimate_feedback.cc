#include "sim/loop/estimate_feedback.h"

#include <sstream>

#include "sim/loop/wall_time.h"

namespace dve {

EstimateFeedback::EstimateFeedback(const EstimatorConfig& config)
    : config_(config), front_end_(config.features), estimator_(config.filter) {}

std::string EstimateFeedback::Describe() const {
  std::ostringstream out;
  out << "estimate (multimodal front end, gamma " << config_.features.selection.gamma
      << ", + robot-centric EKF, started from the true state at t = 0)";
  return out.str();
}

void EstimateFeedback::Start(const TruthState& truth) {
  const FilterInitConfig& init = config_.filter.init;
  StateEstimate start = EstimateAtTruth(truth);
  Eigen::Matrix<double, kNavErrorDim, 1> sigma;
  sigma << Eigen::Vector3d::Constant(init.position_sigma),
      Eigen::Vector3d(init.roll_pitch_sigma, init.roll_pitch_sigma, init.yaw_sigma),
      Eigen::Vector3d::Constant(init.velocity_sigma),
      Eigen::Vector3d::Constant(init.gyro_bias_sigma),
      Eigen::Vector3d::Constant(init.accel_bias_sigma);
  start.covariance = sigma.cwiseAbs2().asDiagonal();
  estimator_.InitializeFromState(start);
}

EstimatorUpdateReport EstimateFeedback::AddRgbd(const RgbdFrame& frame, double* front_end_s,
                                                double* filter_s) {
  auto start = WallClock::now();
  last_detections_ = front_end_.Detect(frame);
  *front_end_s = SecondsSince(start);
  start = WallClock::now();
  EstimatorUpdateReport report =
      estimator_.AddFeatures(frame.t, last_detections_, frame.intrinsics, front_end_.Search());
  *filter_s = SecondsSince(start);
  return report;
}

}  // namespace dve
