#pragma once

#include <opencv2/core/mat.hpp>

/// Box smoothing of a depth image that refuses to mix in invalid pixels, for the descriptor's
/// normals: a box that holds any invalid pixel gives 0 (invalid), so that a normal never leans
/// toward the 0 of a hole.
namespace dve {

/// `depth`: CV_32FC1 metres, invalid where not > 0 (0, negative or NaN). out(v, u) is the mean
/// of the (2 h + 1)^2 box centred on (v, u), `half_size_px` = h >= 1, with the image's border
/// pixels repeated beyond it; 0 where the box holds an invalid pixel. The sums are done in
/// double, where for depths from 1 mm to 65.5 m and h <= 20 they are exact (24 bits of a
/// float's mantissa, 16 of range, 11 of carries: 51 < 53), so the mean is the correctly
/// rounded float of sum * (1.0 / box area), whatever the order of the additions: bit for bit
/// what OpenCV's boxFilter gives there, without its separate mask passes. `out` is reused when
/// it has the right size and must not alias `depth`.
void SmoothValidDepth(const cv::Mat& depth, int half_size_px, cv::Mat& out);

}  // namespace dve
