#include "estimator/features/matching.h"

#include <limits>

#include "estimator/core/assert.h"

namespace dve {

std::vector<FeatureMatch> MatchFeatures(
    const FeatureList& query, const FeatureList& train, const DescriptorMatchConfig& config,
    const std::vector<std::optional<SearchWindow>>& windows) {
  DVE_DEMAND(windows.empty() || windows.size() == query.size());
  constexpr int kNone = std::numeric_limits<int>::max();
  std::vector<FeatureMatch> candidates;
  for (int q = 0; q < static_cast<int>(query.size()); ++q) {
    const std::optional<SearchWindow>* window = windows.empty() ? nullptr : &windows[q];
    int best = kNone, second = kNone, best_index = -1;
    for (int t = 0; t < static_cast<int>(train.size()); ++t) {
      if (window != nullptr && window->has_value() && !(*window)->Contains(train[t].uv_px)) {
        continue;
      }
      const int d = HammingDistance(query[q].descriptor, train[t].descriptor);
      if (d < best) {
        second = best;
        best = d;
        best_index = t;
      } else if (d < second) {
        second = d;
      }
    }
    if (best_index < 0 || best > config.max_distance) continue;
    if (config.ratio < 1.0 && second != kNone && !(best < config.ratio * second)) continue;
    candidates.push_back({q, best_index, best});
  }
  if (!config.cross_check) return candidates;

  std::vector<FeatureMatch> mutual;
  for (const FeatureMatch& m : candidates) {
    bool is_nearest = true;
    for (int q = 0; q < static_cast<int>(query.size()) && is_nearest; ++q) {
      if (q == m.query) continue;
      const std::optional<SearchWindow>* window = windows.empty() ? nullptr : &windows[q];
      if (window != nullptr && window->has_value() && !(*window)->Contains(train[m.train].uv_px)) {
        continue;
      }
      const int d = HammingDistance(query[q].descriptor, train[m.train].descriptor);
      if (d < m.distance || (d == m.distance && q < m.query)) is_nearest = false;
    }
    if (is_nearest) mutual.push_back(m);
  }
  return mutual;
}

}  // namespace dve
