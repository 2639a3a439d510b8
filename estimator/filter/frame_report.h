#pragma once

#include <array>
#include <string>

#include "estimator/core/time.h"
#include "estimator/features/feature.h"

namespace dve::filter {

/// Counts split by feature modality (visual, depth, multimodal).
struct ModalityCounts {
  std::array<int, 3> counts{0, 0, 0};
  int& operator[](FeatureModality m) { return counts[static_cast<int>(m)]; }
  int operator[](FeatureModality m) const { return counts[static_cast<int>(m)]; }
  int Total() const { return counts[0] + counts[1] + counts[2]; }
};

/// What one camera update did. A tracked feature is `matched` when its search window held a
/// match, `gated` when the match then failed the chi-square test, `used` when it updated the
/// state. Modality is the detection's when matching among detections, the tracked feature's
/// with guided matching (feature_search.h).
struct FrameReport {
  TimeNs t = 0;                   ///< frame time [ns]
  ModalityCounts detected;        ///< detections handed in by the front end
  ModalityCounts matched;         ///< found by a tracked feature's descriptor search
  ModalityCounts gated;           ///< matched, rejected by the chi-square gate
  ModalityCounts used;            ///< matched and used in the update
  ModalityCounts initialised;     ///< new features added to free slots
  int tracked_before = 0;         ///< active slots when the frame arrived
  int lost = 0;                   ///< slots dropped (misses, out of view, invalid depth, age)
  int tracked_after = 0;          ///< active slots after feature management
  int depth_initialised = 0;      ///< of the new features, how many got rho from depth
  int depth_used = 0;             ///< tracked features updated with their measured depth
  int depth_gated = 0;            ///< ... whose depth failed the gate
  double mean_used_chi2 = 0.0;    ///< mean normalised innovation squared of the used ones
};

/// Why and when the filter stopped trusting itself.
struct Divergence {
  bool diverged = false;
  TimeNs t = 0;          ///< time of detection [ns]
  std::string reason;    ///< "non-finite state", "covariance not positive definite", ...
};

}  // namespace dve::filter
