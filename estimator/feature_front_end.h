#pragma once

#include "estimator/features/feature_extractor.h"
#include "estimator/front_end.h"

namespace dve {

/// The paper's multimodal front end (FeatureExtractor) behind the estimator's FrontEnd
/// interface. Keeps the report of the last frame, so a run can log detections by modality.
class FeatureFrontEnd : public FrontEnd {
 public:
  /// Throws ConfigError on an invalid config.
  explicit FeatureFrontEnd(const FeaturesConfig& config) : extractor_(config) {}

  FeatureList Detect(const RgbdFrame& frame) override {
    return extractor_.Extract(frame, &last_report_);
  }

  FeatureSearch* Search() override { return &extractor_; }

  /// What the last Detect found (candidates, spacing, counts by modality; no score maps).
  const FrontEndReport& last_report() const { return last_report_; }

 private:
  FeatureExtractor extractor_;
  FrontEndReport last_report_;
};

}  // namespace dve
