#pragma once

#include <cstddef>
#include <vector>

#include "sim/eval/trajectory.h"

namespace dve::eval {

/// One matched pair of poses, by index into the ground truth and the estimate.
struct AssociatedPair {
  std::size_t gt_index;
  std::size_t est_index;
};

/// Matches timestamps as the TUM RGB-D benchmark's associate.py (and rpg_trajectory_evaluation)
/// do: every pair with |t_gt - (t_est + offset)| < max_difference is a candidate; candidates are
/// taken greedily from the smallest difference on, each pose used at most once; the result is
/// in estimate-time order. Ties are broken by index so the result is deterministic.
/// max_difference and offset in seconds; max_difference must be > 0.
std::vector<AssociatedPair> Associate(const Trajectory& gt, const Trajectory& est,
                                      double max_difference_s, double offset_s = 0.0);

}  // namespace dve::eval
