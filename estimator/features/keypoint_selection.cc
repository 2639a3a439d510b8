#include "estimator/features/keypoint_selection.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "estimator/core/assert.h"

namespace dve {
namespace {

// Greedy minimum-spacing selection over candidates sorted best first; stops at `limit` points.
class SpacedSelector {
 public:
  SpacedSelector(const std::vector<SelectedKeypoint>& sorted, int cols, int rows)
      : sorted_(sorted), cols_(cols), rows_(rows) {}

  std::vector<int> Select(double spacing, int limit) const {
    const double cell = std::max(spacing, 1.0);
    const int grid_cols = static_cast<int>(cols_ / cell) + 1;
    const int grid_rows = static_cast<int>(rows_ / cell) + 1;
    // Chosen points per cell as singly linked lists (head per cell, next per point): one flat
    // allocation per call instead of a vector per cell; the bisection calls this ~10 times.
    std::vector<int> head(static_cast<std::size_t>(grid_cols) * grid_rows, -1);
    std::vector<int> next(sorted_.size(), -1);
    const double spacing_sq = spacing * spacing;
    std::vector<int> chosen;
    for (int i = 0; i < static_cast<int>(sorted_.size()) &&
                    static_cast<int>(chosen.size()) < limit;
         ++i) {
      const SelectedKeypoint& c = sorted_[i];
      const int gu = static_cast<int>(c.u / cell), gv = static_cast<int>(c.v / cell);
      bool free = true;
      for (int dv = -1; dv <= 1 && free; ++dv) {
        for (int du = -1; du <= 1 && free; ++du) {
          const int nu = gu + du, nv = gv + dv;
          if (nu < 0 || nv < 0 || nu >= grid_cols || nv >= grid_rows) continue;
          for (int j = head[static_cast<std::size_t>(nv) * grid_cols + nu]; j >= 0; j = next[j]) {
            const double eu = sorted_[j].u - c.u, ev = sorted_[j].v - c.v;
            if (eu * eu + ev * ev < spacing_sq) {
              free = false;
              break;
            }
          }
        }
      }
      if (!free) continue;
      int& cell_head = head[static_cast<std::size_t>(gv) * grid_cols + gu];
      next[i] = cell_head;
      cell_head = i;
      chosen.push_back(i);
    }
    return chosen;
  }

 private:
  const std::vector<SelectedKeypoint>& sorted_;
  int cols_, rows_;
};

}  // namespace

cv::Mat CombineScoreMaps(const cv::Mat& visual, const cv::Mat& depth, double gamma, double s_sat) {
  cv::Mat combined;
  CombineScoreMaps(visual, depth, gamma, s_sat, combined);
  return combined;
}

void CombineScoreMaps(const cv::Mat& visual, const cv::Mat& depth, double gamma, double s_sat,
                      cv::Mat& combined) {
  DVE_DEMAND(visual.type() == CV_32FC1 && depth.type() == CV_32FC1);
  DVE_DEMAND(visual.size() == depth.size());
  cv::addWeighted(visual, gamma, depth, 1.0 - gamma, 0.0, combined);
  cv::min(combined, s_sat, combined);
}

Selection SelectKeypoints(const cv::Mat& combined, const cv::Mat& visual, const cv::Mat& depth,
                          const SelectionConfig& config) {
  DVE_DEMAND(combined.type() == CV_32FC1);
  DVE_DEMAND(combined.size() == visual.size() && combined.size() == depth.size());
  const int b = config.border_px;
  std::vector<SelectedKeypoint> candidates;
  if (combined.cols > 2 * b && combined.rows > 2 * b) {
    // C_s is sparse: let OpenCV's vectorised scan find the non-zero pixels (raster order).
    std::vector<cv::Point> nonzero;
    cv::findNonZero(combined(cv::Rect(b, b, combined.cols - 2 * b, combined.rows - 2 * b)) > 0.0f,
                    nonzero);
    candidates.reserve(nonzero.size());
    for (const cv::Point& p : nonzero) {
      const int u = p.x + b, v = p.y + b;
      const float visual_score = visual.at<float>(v, u), depth_score = depth.at<float>(v, u);
      const bool has_visual = config.gamma > 0.0 && visual_score > 0.0f;
      const bool has_depth = config.gamma < 1.0 && depth_score > 0.0f;
      const FeatureModality modality = has_visual && has_depth ? FeatureModality::kMultimodal
                                       : has_visual            ? FeatureModality::kVisual
                                                               : FeatureModality::kDepth;
      const float unsaturated =
          static_cast<float>(config.gamma * visual_score + (1.0 - config.gamma) * depth_score);
      candidates.push_back({u, v, combined.at<float>(v, u), unsaturated, modality});
    }
  }
  // Stable sort keeps raster order among fully equal points: deterministic ties.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const SelectedKeypoint& a, const SelectedKeypoint& b) {
                     if (a.score != b.score) return a.score > b.score;
                     return a.unsaturated > b.unsaturated;
                   });

  Selection out;
  out.candidate_count = static_cast<int>(candidates.size());
  const SpacedSelector selector(candidates, combined.cols, combined.rows);
  const int target =
      static_cast<int>(std::ceil(config.target_count * config.oversampling - 1e-9));
  double spacing = config.max_spacing_px;
  if (static_cast<int>(selector.Select(spacing, target).size()) < target) {
    double lo = config.min_spacing_px, hi = config.max_spacing_px;
    if (static_cast<int>(selector.Select(lo, target).size()) >= target) {
      // Invariant: lo yields the target, hi does not.
      while (hi - lo > 0.25) {
        const double mid = 0.5 * (lo + hi);
        if (static_cast<int>(selector.Select(mid, target).size()) >= target) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
    }
    spacing = lo;
  }
  out.spacing_px = spacing;
  for (const int i : selector.Select(spacing, config.target_count)) {
    out.keypoints.push_back(candidates[i]);
  }
  return out;
}

}  // namespace dve
