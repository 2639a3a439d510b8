#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include "estimator/features/feature.h"

/// Hamming matching of two sets of described features, optionally restricted per query to a
/// search window. The loop's filter does not use it (it matches by guided search,
/// feature_search.h); `dve eval-features` scores descriptors with it.
namespace dve {

/// How MatchFeatures accepts a nearest neighbour.
struct DescriptorMatchConfig {
  int max_distance = 80;  ///< largest accepted Hamming distance [bits of 256]
  /// Lowe-style ratio: accept only if best < ratio * second best; 1 turns the test off.
  double ratio = 1.0;
  bool cross_check = true;  ///< keep only mutual nearest neighbours (as BRAND's own matcher)
};

/// Axis-aligned window in the image of the train features [px]: |u - centre.x| <= half.x and
/// |v - centre.y| <= half.y.
struct SearchWindow {
  Eigen::Vector2d center_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size_px = Eigen::Vector2d::Zero();

  bool Contains(const Eigen::Vector2d& uv_px) const {
    return std::abs(uv_px.x() - center_px.x()) <= half_size_px.x() &&
           std::abs(uv_px.y() - center_px.y()) <= half_size_px.y();
  }
};

struct FeatureMatch {
  int query = -1;     ///< index into the query list
  int train = -1;     ///< index into the train list
  int distance = 0;   ///< Hamming distance [bits]
};

/// For each query, its nearest train feature (ties: the lower index) among those inside its
/// window (all when `windows` is empty or the query's entry is nullopt), accepted when the
/// distance is at most max_distance, passes the ratio test against the second nearest and, with
/// cross_check, when the query is also the train feature's nearest query. `windows`, if given,
/// has one entry per query. Returned in query order.
std::vector<FeatureMatch> MatchFeatures(
    const FeatureList& query, const FeatureList& train, const DescriptorMatchConfig& config,
    const std::vector<std::optional<SearchWindow>>& windows = {});

}  // namespace dve
