#include "sim/render/depth_image.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace dve {
namespace {

void RequireDepth(const cv::Mat& depth_m) {
  if (depth_m.type() != CV_32FC1) throw std::invalid_argument("depth image must be CV_32FC1");
}

}  // namespace

cv::Mat DepthToMillimetres(const cv::Mat& depth_m) {
  RequireDepth(depth_m);
  cv::Mat mm;
  depth_m.convertTo(mm, CV_16UC1, 1000.0);  // rounds and saturates
  return mm;
}

cv::Mat DepthPreview(const cv::Mat& depth_m, double max_depth_m) {
  RequireDepth(depth_m);
  cv::Mat grey;
  depth_m.convertTo(grey, CV_8UC1, 255.0 / max_depth_m);
  cv::Mat preview;
  cv::applyColorMap(grey, preview, cv::COLORMAP_TURBO);
  preview.setTo(cv::Scalar(0, 0, 0), depth_m <= 0.0f);
  return preview;
}

double MeanGrey(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return cv::mean(grey)[0];
}

}  // namespace dve
