#pragma once

#include <string>

#include "estimator/core/estimate.h"
#include "sim/physics/plant.h"

namespace dve {

/// What the position controller reads. The controller never sees anything else, so an
/// estimator plugs in here: it consumes the sensor samples of stage 2 and returns its estimate.
class StateFeedback {
 public:
  virtual ~StateFeedback() = default;
  virtual std::string Describe() const = 0;
  /// The state the controller acts on at the present tick.
  virtual StateEstimate Current() const = 0;
};

/// The plant's true p_WB, q_WB and v_WB_W as a tracking estimate with zero covariance: what
/// TruthFeedback reports, and where the estimator under test starts.
StateEstimate EstimateAtTruth(const TruthState& truth);

/// Truth as the estimate (controller tests): the plant's true p_WB, q_WB and v_WB_W.
class TruthFeedback : public StateFeedback {
 public:
  explicit TruthFeedback(const Plant& plant) : plant_(plant) {}
  std::string Describe() const override { return "truth (plant state, no estimator)"; }
  StateEstimate Current() const override { return EstimateAtTruth(plant_.Truth()); }

 private:
  const Plant& plant_;
};

}  // namespace dve
