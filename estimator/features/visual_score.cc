#include "estimator/features/visual_score.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "estimator/core/assert.h"

namespace dve {

VisualScorer::VisualScorer(const VisualScoreConfig& config) : config_(config) {
  config_.Validate();
  orb_ = cv::ORB::create(config_.max_keypoints, static_cast<float>(config_.pyramid_scale),
                         config_.pyramid_levels, config_.orb_edge_threshold, 0, 2,
                         cv::ORB::HARRIS_SCORE, 31, config_.fast_threshold);
}

cv::Mat VisualScorer::ScoreMap(const cv::Mat& gray) const {
  cv::Mat map;
  ScoreMap(gray, map);
  return map;
}

void VisualScorer::ScoreMap(const cv::Mat& gray, cv::Mat& map) const {
  DVE_DEMAND(gray.type() == CV_8UC1);
  map.create(gray.size(), CV_32FC1);
  map.setTo(0.0f);
  std::vector<cv::KeyPoint> keypoints;
  orb_->detect(gray, keypoints);
  float best = 0.0f;
  for (const cv::KeyPoint& k : keypoints) {
    if (k.response >= config_.min_harris_score) best = std::max(best, k.response);
  }
  if (best <= 0.0f) return;
  for (const cv::KeyPoint& k : keypoints) {
    if (k.response < config_.min_harris_score) continue;
    const int u = std::clamp(static_cast<int>(std::lround(k.pt.x)), 0, gray.cols - 1);
    const int v = std::clamp(static_cast<int>(std::lround(k.pt.y)), 0, gray.rows - 1);
    float& cell = map.at<float>(v, u);
    cell = std::max(cell, k.response / best);
  }
}

}  // namespace dve
