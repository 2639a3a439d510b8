#pragma once

#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>

#include "estimator/core/measurements.h"
#include "estimator/estimator.h"
#include "estimator/features/feature.h"

/// `dve run --video`: an MP4 of the onboard view, one video frame per camera frame. Left: the
/// colour image the estimator saw, with a display gain so that dark frames stay readable (the
/// gain is printed on the frame); detections as small rings and tracked features as filled
/// dots, coloured by modality (visual green, depth blue, multimodal magenta). Right: the
/// registered depth, colour-mapped over 0 to max_depth_m, missing depth black.
namespace dve::cli {

struct VideoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class RunVideo {
 public:
  /// Opens `path` (x.mp4) for writing through OpenCV's FFmpeg backend (codec mp4v) at `fps`.
  /// The file is written as x.partial.mp4 and renamed by Finish(), so an interrupted run never
  /// leaves a video that looks complete. Throws VideoError when it cannot be opened.
  RunVideo(const std::string& path, double fps, const CameraIntrinsics& intrinsics,
           double max_depth_m = 6.0);
  ~RunVideo();

  /// Adds one frame: the image and depth the estimator saw, its detections and its tracked
  /// features after the update.
  void Add(const RgbdFrame& frame, const FeatureList& detections, const Estimator& estimator);
  /// Closes the file, checks that it holds every frame and moves it to its final name. Returns
  /// the frame count; throws VideoError naming the file when the MP4 is incomplete.
  int Finish();

 private:
  std::string path_, partial_path_;
  double max_depth_m_;
  cv::VideoWriter writer_;
  cv::Mat canvas_;
  int frames_ = 0;
  bool finished_ = false;
};

}  // namespace dve::cli
