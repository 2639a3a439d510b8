#include "sim/loop/state_feedback.h"

namespace dve {

StateEstimate EstimateAtTruth(const TruthState& truth) {
  StateEstimate x;
  x.t = truth.t;
  x.status = EstimatorStatus::kTracking;
  x.p_WB = truth.p_WB;
  x.q_WB = truth.q_WB;
  x.v_WB_W = truth.v_WB_W;
  x.covariance.setZero();
  return x;
}

}  // namespace dve
