#pragma once

#include <vector>

#include "estimator/features/feature.h"
#include "estimator/filter/filter_state.h"
#include "estimator/filter/update.h"

/// One-point consensus among a frame's matches (Civera et al., "1-Point RANSAC for EKF
/// filtering", 2010). In the robot-centric filter a feature's pixel depends on its own bearing
/// only, so one match's update moves every other feature's predicted pixel through the
/// covariance alone. Every match is tried as that update; the one that most others agree with
/// decides which matches are trusted first. Deterministic: no sampling.
namespace dve::filter {

/// A slot's match, searched from the prior state.
struct SlotMatch {
  int slot = 0;
  FeaturePrediction prediction;  ///< its S includes the match's spread (Feature::match_spread_px2)
  Eigen::Vector2d measured_px = Eigen::Vector2d::Zero();
};

/// Indices into `matches` of the largest agreeing set: the hypothesis h (a match within
/// `gate_chi2` of its own prediction) whose update brings most matches j within `inlier_chi2`
/// of their moved prediction, under j's measurement noise alone (S_j without the state's
/// share). A tie goes to the smaller sum of those chi-squares, then to the earlier hypothesis.
/// Empty when no match passes its gate.
std::vector<int> AgreeingMatches(const FilterState& state, const std::vector<SlotMatch>& matches,
                                 double inlier_chi2, double gate_chi2);

}  // namespace dve::filter
