#pragma once

#include "estimator/core/config.h"
#include "estimator/features/features_config.h"

namespace dve {

/// Configuration of the estimator under test (the `estimator` section of a scenario).
struct EstimatorConfig {
  FeaturesConfig features;  ///< multimodal front end (estimator/features)

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("features", features);
  }
  void Validate() const { ValidateNested("features", features); }
};

}  // namespace dve
