#pragma once

#include <string>

#include "sim/eval/score.h"

/// The standard figures of a scored run (the paper's Fig. 5 and Fig. 6).
namespace dve::eval {

/// Top view (x-y) of the ground truth and the aligned estimate [m].
void DrawTopView(const MatchedTrajectories& matched, const SimilarityTransform& transform,
                 const std::string& png_path);

/// Signed position error of the aligned estimate per axis over time [m vs s], one panel each.
void DrawAxisErrors(const AbsoluteError& ate, const std::string& png_path);

}  // namespace dve::eval
