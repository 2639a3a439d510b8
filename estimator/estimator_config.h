#pragma once

#include "estimator/core/config.h"
#include "estimator/features/features_config.h"
#include "estimator/filter/filter_config.h"

namespace dve {

/// Configuration of the estimator under test (the `estimator` section of a scenario).
struct EstimatorConfig {
  FeaturesConfig features;  ///< multimodal front end (estimator/features)
  FilterConfig filter;      ///< robot-centric EKF (estimator/filter)

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("features", features);
    a.Field("filter", filter);
  }
  void Validate() const {
    ValidateNested("features", features);
    ValidateNested("filter", filter);
  }
};

}  // namespace dve
