#pragma once

#include <opencv2/core/mat.hpp>

#include "estimator/core/stereo_depth.h"

/// The depth of a keypoint: the registered depth at its pixel (the paper's reading), or the
/// depth of the nearest surface around it.
///
/// Depth features sit on occluding edges by construction (eq. 1 scores the foreground side),
/// and there the D435 drops pixels or reports "flying" depths between the two surfaces. A
/// single pixel then gives a depth that may be up to the whole edge step wrong, or none. The
/// foreground reading takes the nearest cluster of valid depths in a small window, and reports
/// how far the window reaches behind it, so a caller can widen its uncertainty at edges.
namespace dve {

struct KeypointDepth {
  double depth_m = 0.0;  ///< planar depth [m]; 0 = none
  /// How far the farthest valid depth in the window lies behind depth_m [m] when that is more
  /// than the foreground cluster's noise (an occluding edge, or a flying pixel), else 0.
  double edge_step_m = 0.0;
};

/// The depth at pixel (u, v) of `depth` (CV_32FC1 [m], 0 = invalid); no edge step.
KeypointDepth PixelDepth(const cv::Mat& depth, int u, int v);

/// The median of the foreground cluster among the valid depths of the (2 radius + 1)^2 window
/// at (u, v): the depths within 4 sigma_z (of the nearest one, `stereo`'s noise) of the nearest.
/// 4 sigma_z is about 3 sigma of the difference of two noisy samples of one surface.
KeypointDepth ForegroundDepth(const cv::Mat& depth, int u, int v, int radius_px,
                              const StereoDepthSpec& stereo);

}  // namespace dve
