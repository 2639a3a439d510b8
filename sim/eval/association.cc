#include "sim/eval/association.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <tuple>

namespace dve::eval {

std::vector<AssociatedPair> Associate(const Trajectory& gt, const Trajectory& est,
                                      double max_difference_s, double offset_s) {
  if (!(max_difference_s > 0.0)) {
    throw std::invalid_argument("association: max difference must be > 0 s");
  }
  const TimeNs max_difference = SecondsToNs(max_difference_s);
  const TimeNs offset = SecondsToNs(offset_s);

  struct Candidate {
    TimeNs difference;
    std::size_t gt_index;
    std::size_t est_index;
  };
  std::vector<Candidate> candidates;
  for (std::size_t e = 0; e < est.size(); ++e) {
    const TimeNs t = est[e].t + offset;
    // Ground truth is sorted: scan only the window (t - max, t + max).
    auto it = std::upper_bound(gt.begin(), gt.end(), t - max_difference,
                               [](TimeNs value, const StampedPose& p) { return value < p.t; });
    for (; it != gt.end() && it->t < t + max_difference; ++it) {
      candidates.push_back({std::llabs(it->t - t), std::size_t(it - gt.begin()), e});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.difference, a.est_index, a.gt_index) <
           std::tie(b.difference, b.est_index, b.gt_index);
  });

  std::vector<bool> gt_used(gt.size(), false), est_used(est.size(), false);
  std::vector<AssociatedPair> pairs;
  for (const Candidate& c : candidates) {
    if (gt_used[c.gt_index] || est_used[c.est_index]) continue;
    gt_used[c.gt_index] = est_used[c.est_index] = true;
    pairs.push_back({c.gt_index, c.est_index});
  }
  std::sort(pairs.begin(), pairs.end(), [](const AssociatedPair& a, const AssociatedPair& b) {
    return a.est_index < b.est_index;
  });
  return pairs;
}

}  // namespace dve::eval
