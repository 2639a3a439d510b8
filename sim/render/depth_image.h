#pragma once

#include <opencv2/core/mat.hpp>

/// Rendered images for files and people.
namespace dve {

/// Metric depth (CV_32FC1 [m], 0 = invalid) as CV_16UC1 millimetres, rounded; 0 stays 0 and
/// depth beyond 65.535 m saturates. The usual 16-bit depth PNG format (TUM RGB-D uses a scale
/// of 5000 per metre; ours is 1000).
cv::Mat DepthToMillimetres(const cv::Mat& depth_m);

/// A colour-mapped view of depth (CV_8UC3 BGR): near is blue, far is red (OpenCV's TURBO map
/// over [0, max_depth_m]); invalid pixels are black.
cv::Mat DepthPreview(const cv::Mat& depth_m, double max_depth_m);

/// Mean grey level of a BGR image (OpenCV's luma weights), 0 to 255.
double MeanGrey(const cv::Mat& bgr);

}  // namespace dve
