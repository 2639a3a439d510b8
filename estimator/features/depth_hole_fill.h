#pragma once

#include <opencv2/core/mat.hpp>

/// Fills the D435's scattered dropouts before the front end reads the depth image.
///
/// The depth score (eq. 1) needs all four neighbours of a pixel valid and the gradient test all
/// eight, so a single dropout blanks a 3 x 3 patch. The D435 drops pixels exactly where depth
/// features are, at occluding edges, and scatters them over distant surfaces: without filling,
/// a frame of low crates 2-4 m away keeps about one corner. librealsense has a hole-filling
/// post-processing filter for the same reason; this one takes the median of the valid
/// neighbours, which keeps an edge where it is (the nearest or farthest neighbour would grow
/// one side of it).
namespace dve {

/// `depth`: CV_32FC1 metres, 0 = invalid. Every invalid pixel with at least
/// `min_valid_neighbours` (1-8) valid pixels among its 8 neighbours takes their median (the
/// upper one of an even count); the others stay 0. Valid pixels are copied unchanged. `out` is
/// reused when it already has the right size and must not alias `depth`.
void FillDepthHoles(const cv::Mat& depth, int min_valid_neighbours, cv::Mat& out);

}  // namespace dve
