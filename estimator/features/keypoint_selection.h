#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "estimator/features/feature.h"
#include "estimator/features/features_config.h"

/// Combined score map (paper, eq. 2) and the selection of keypoints from it.
namespace dve {

/// C_s = min(gamma V_s + (1 - gamma) D_s, s_sat), per pixel. All maps CV_32FC1, same size.
cv::Mat CombineScoreMaps(const cv::Mat& visual, const cv::Mat& depth, double gamma, double s_sat);
void CombineScoreMaps(const cv::Mat& visual, const cv::Mat& depth, double gamma, double s_sat,
                      cv::Mat& combined);

struct SelectedKeypoint {
  int u = 0, v = 0;      ///< pixel [px]
  float score = 0.0f;    ///< C_s at the pixel
  float unsaturated = 0.0f;  ///< gamma V_s + (1 - gamma) D_s: orders points that C_s ties
  FeatureModality modality = FeatureModality::kVisual;
};

struct Selection {
  std::vector<SelectedKeypoint> keypoints;  ///< best first
  double spacing_px = 0.0;  ///< the minimum spacing the adaptation settled on [px]
  int candidate_count = 0;  ///< pixels with C_s > 0 inside the border
};

/// Greedy selection, best score first, of points at least `spacing`
/// apart. The spacing adapts: the largest spacing in [min_spacing_px, max_spacing_px] (bisected
/// to 0.25 px) that still yields oversampling * target_count points is used, and the best
/// target_count of them are kept; if even the smallest spacing yields fewer, the best
/// target_count of those (or all) are kept. So sparse scenes
/// keep every usable point while rich scenes spread their points over the whole image.
/// Points that s_sat makes equal are ordered by their unsaturated score, then in raster order,
/// so the order never depends on where a point happens to lie unless the scores are equal too.
/// Modality: which maps contribute a non-zero weighted score at the pixel.
Selection SelectKeypoints(const cv::Mat& combined, const cv::Mat& visual, const cv::Mat& depth,
                          const SelectionConfig& config);

}  // namespace dve
