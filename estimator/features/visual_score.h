#pragma once

#include <opencv2/core/mat.hpp>
#include <opencv2/features2d.hpp>

#include "estimator/features/features_config.h"

/// Visual score map V_s (paper, "Feature Detection"): ORB keypoints (FAST on a pyramid, scored by
/// the Harris measure), kept when their Harris score is at least lambda, scores divided by the
/// largest kept score and written at their pixel. Everything else is 0.
namespace dve {

class VisualScorer {
 public:
  explicit VisualScorer(const VisualScoreConfig& config);

  /// `gray`: CV_8UC1. Returns a CV_32FC1 map of the same size with values in [0, 1].
  cv::Mat ScoreMap(const cv::Mat& gray) const;
  /// The same into `map` (reused when it has the right size).
  void ScoreMap(const cv::Mat& gray, cv::Mat& map) const;

 private:
  VisualScoreConfig config_;
  cv::Ptr<cv::ORB> orb_;
};

}  // namespace dve
