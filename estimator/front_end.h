#pragma once

#include "estimator/core/measurements.h"
#include "estimator/features/feature.h"

namespace dve {

/// What the estimator needs from a front end: the selected, described features of one RGB-D
/// frame. The multimodal ORB + depth front end (estimator/features) implements it; tests feed
/// features straight to Estimator::AddFeatures instead.
class FrontEnd {
 public:
  virtual ~FrontEnd() = default;
  /// Selected keypoints with descriptors, in the front end's order (pixels of C [px]).
  virtual FeatureList Detect(const RgbdFrame& frame) = 0;
};

}  // namespace dve
