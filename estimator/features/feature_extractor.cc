#include "estimator/features/feature_extractor.h"

#include <opencv2/imgproc.hpp>

#include "estimator/core/assert.h"

namespace dve {

cv::Mat ToGray(const cv::Mat& color) {
  DVE_DEMAND(color.type() == CV_8UC3 || color.type() == CV_8UC1);
  if (color.type() == CV_8UC1) return color;
  cv::Mat gray;
  cv::cvtColor(color, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

FeatureExtractor::FeatureExtractor(const FeaturesConfig& config)
    : config_(config), visual_(config.visual), brand_(config.brand) {
  config_.Validate();
}

void FeatureExtractor::PrepareFrame(const RgbdFrame& frame) {
  DVE_DEMAND(frame.depth.type() == CV_32FC1);
  DVE_DEMAND(frame.color.size() == frame.depth.size());
  DVE_DEMAND(frame.color.type() == CV_8UC3 || frame.color.type() == CV_8UC1);
  if (frame.color.type() == CV_8UC3) {
    cv::cvtColor(frame.color, gray_, cv::COLOR_BGR2GRAY);  // reuses gray_ between frames
  } else {
    gray_ = frame.color;
  }
  brand_.SetFrame(gray_, frame.depth, frame.intrinsics);
}

FeatureList FeatureExtractor::Extract(const RgbdFrame& frame, FrontEndReport* report,
                                      bool keep_maps) {
  PrepareFrame(frame);
  const SelectionConfig& sel = config_.selection;
  // A modality with zero weight contributes nothing to C_s, so its map is not computed.
  if (no_score_.size() != gray_.size()) no_score_ = cv::Mat::zeros(gray_.size(), CV_32FC1);
  if (sel.gamma > 0.0) visual_.ScoreMap(gray_, visual_score_);
  if (sel.gamma < 1.0) ComputeDepthScores(frame.depth, config_.depth, depth_scores_);
  const cv::Mat& visual = sel.gamma > 0.0 ? visual_score_ : no_score_;
  const cv::Mat& depth = sel.gamma < 1.0 ? depth_scores_.score : no_score_;
  CombineScoreMaps(visual, depth, sel.gamma, sel.s_sat, combined_score_);
  const cv::Mat& combined = combined_score_;
  const Selection selection = SelectKeypoints(combined, visual, depth, sel);

  FeatureList features;
  features.reserve(selection.keypoints.size());
  for (const SelectedKeypoint& k : selection.keypoints) {
    Feature f;
    f.uv_px = Eigen::Vector2d(k.u, k.v);
    f.score = k.score;
    f.modality = k.modality;
    const BrandResult brand = brand_.Describe(f.uv_px);
    f.depth_m = brand.depth_m;
    f.descriptor = brand.descriptor;
    features.push_back(f);
  }
  if (report != nullptr) {
    *report = FrontEndReport{};
    report->candidate_count = selection.candidate_count;
    report->spacing_px = selection.spacing_px;
    for (const Feature& f : features) {
      report->visual_count += f.modality == FeatureModality::kVisual;
      report->depth_count += f.modality == FeatureModality::kDepth;
      report->multimodal_count += f.modality == FeatureModality::kMultimodal;
    }
    if (keep_maps) {
      report->visual_score = visual.clone();
      report->depth_score = depth.clone();
      report->combined_score = combined.clone();
    }
  }
  return features;
}

FeatureList FeatureExtractor::DescribeAt(const RgbdFrame& frame,
                                         const std::vector<Eigen::Vector2d>& uv_px) {
  PrepareFrame(frame);
  FeatureList features;
  features.reserve(uv_px.size());
  for (const Eigen::Vector2d& uv : uv_px) {
    Feature f;
    f.uv_px = uv;
    const BrandResult brand = brand_.Describe(uv);
    f.depth_m = brand.depth_m;
    f.descriptor = brand.descriptor;
    features.push_back(f);
  }
  return features;
}

}  // namespace dve
