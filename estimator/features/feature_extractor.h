#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "estimator/core/measurements.h"
#include "estimator/features/brand_descriptor.h"
#include "estimator/features/depth_score.h"
#include "estimator/features/feature.h"
#include "estimator/features/feature_search.h"
#include "estimator/features/features_config.h"
#include "estimator/features/keypoint_depth.h"
#include "estimator/features/keypoint_selection.h"
#include "estimator/features/visual_score.h"

/// The front end of the paper: visual score map, depth score map, combined map and adaptive
/// selection, then the modified BRAND descriptor of every selected keypoint, or (Detect, then
/// DescribeKeypoint) of only those a caller keeps.
namespace dve {

/// What one frame's detection looked like; data for reports, not errors.
struct FrontEndReport {
  int candidate_count = 0;   ///< pixels with C_s > 0 inside the border
  double spacing_px = 0.0;   ///< spacing the adaptive selection settled on [px]
  int visual_count = 0;      ///< selected features by modality
  int depth_count = 0;
  int multimodal_count = 0;
  cv::Mat visual_score;      ///< V_s (CV_32FC1); kept only with keep_maps
  cv::Mat depth_score;       ///< D_s
  cv::Mat combined_score;    ///< C_s
};

class FeatureExtractor : public FeatureSearch {
 public:
  explicit FeatureExtractor(const FeaturesConfig& config);

  /// Detects and describes. `frame.color` CV_8UC3 (BGR) or CV_8UC1; `frame.depth` CV_32FC1 [m].
  FeatureList Extract(const RgbdFrame& frame, FrontEndReport* report = nullptr,
                      bool keep_maps = false);
  /// Detects only: the selected keypoints (pixel, score, modality), in Extract's order;
  /// DescribeKeypoint completes any of them while this frame is the extractor's last.
  FeatureList Detect(const RgbdFrame& frame, FrontEndReport* report = nullptr,
                     bool keep_maps = false);
  /// A keypoint of the last frame with its depth, descriptor, orientation and depth template,
  /// exactly as Extract describes it.
  Feature DescribeKeypoint(const Feature& keypoint) override;

  /// Describes given pixel positions of a frame (no detection): evaluation at known
  /// correspondences. Modality and score are left at their defaults. With `angle_rad` every
  /// descriptor is oriented at it (image axes [rad]) instead of its measured orientation.
  FeatureList DescribeAt(const RgbdFrame& frame, const std::vector<Eigen::Vector2d>& uv_px,
                         std::optional<double> angle_rad = std::nullopt);

  /// Guided matching in the frame of the last Extract, Detect or DescribeAt: the window's pixels
  /// on a grid of match.search_grid_step_px, then the 1-px neighbours of the best. The cost is the
  /// Hamming distance to the query's descriptor, each candidate described with query.angle_rad;
  /// or, when the query asks for its depth shape or its descriptor has fewer than
  /// match.search_min_bits bits set, the depth-template difference (feature.h). The smallest
  /// cost wins; the pixel nearest the window centre breaks a tie. No match above the cost limit
  /// (query.max_distance or match.template_max_cost_m), or when a grid pixel farther than
  /// match.search_exclusion_px from the winner comes within match.search_ratio of its cost (an
  /// ambiguous window). The match's modality is left at its default (the caller knows the
  /// tracked one).
  std::optional<Feature> Search(const SearchQuery& query) override;

  const FeaturesConfig& config() const { return config_; }

 private:
  void PrepareFrame(const RgbdFrame& frame);

  FeaturesConfig config_;
  VisualScorer visual_;
  BrandExtractor brand_;
  cv::Mat gray_;
  cv::Mat filled_depth_;  ///< the frame's depth with its dropouts filled (DepthScoreConfig)
  cv::Mat depth_;         ///< the depth every step reads: filled_depth_ or the frame's own
  // Per-frame scores, kept between frames to reuse their memory.
  ScoredPixels visual_points_;
  DepthScores depth_scores_;
  /// One described pixel of a guided search; the vector is kept to reuse its memory.
  struct SearchCandidate {
    Eigen::Vector2d uv;
    double cost;  ///< Hamming distance [bits] or template difference [m]
    BrandResult brand;
  };
  /// The depth of a keypoint or match at a pixel (DepthScoreConfig::keypoint_depth).
  KeypointDepth DepthAt(const Eigen::Vector2d& uv_px) const;
  /// Describes a keypoint or match: descriptor, orientation, depth and depth template.
  void Describe(const BrandResult& brand, Feature& f) const;
  /// The depth template at a pixel (feature.h).
  DepthTemplate TemplateAt(const Eigen::Vector2d& uv_px) const;
  /// The D435's sigma_z at a pixel's depth [m]; 0 where the pixel has no depth.
  double DepthSigmaAt(const Eigen::Vector2d& uv_px) const;
  /// The ratio test: `best` beats every one of the first `grid_count` candidates (the search
  /// grid's; coarse to fine, the coarse grid's and its two rings') farther than
  /// search_exclusion_px from it by search_ratio.
  bool Distinct(const SearchCandidate& best, std::size_t grid_count) const;
  /// The cheapest of the first `count` candidates farther than search_exclusion_px from `uv`
  /// (the first of equals), or null: the ratio test's runner-up.
  const SearchCandidate* RunnerUp(const Eigen::Vector2d& uv, std::size_t count) const;
  /// Whether a candidate at `uv` was already considered.
  bool Considered(const Eigen::Vector2d& uv) const;
  /// Feature::match_spread_px2 of `best` among the search's candidates, whose cost excess
  /// weighs them with a Gaussian of sigma `margin` [cost units].
  Eigen::Matrix2d CandidateSpread(const SearchCandidate& best, double margin) const;
  std::vector<SearchCandidate> search_candidates_;
};

/// 8-bit grey of a BGR or grey image.
cv::Mat ToGray(const cv::Mat& color);

}  // namespace dve
