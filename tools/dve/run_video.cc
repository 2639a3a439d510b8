#include "tools/dve/run_video.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "sim/render/depth_image.h"

namespace dve::cli {
namespace {

// BGR colours by modality.
cv::Scalar ModalityColour(FeatureModality m) {
  switch (m) {
    case FeatureModality::kVisual: return {60, 220, 60};
    case FeatureModality::kDepth: return {255, 140, 30};
    case FeatureModality::kMultimodal: return {230, 60, 230};
  }
  return {255, 255, 255};
}

// White text with a black outline, readable on any background.
void Label(cv::Mat& image, const std::string& text, cv::Point at) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 3, cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1, cv::LINE_AA);
}

cv::Point Pixel(const Eigen::Vector2d& uv) {
  return {static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y()))};
}

}  // namespace

RunVideo::RunVideo(const std::string& path, double fps, const CameraIntrinsics& intrinsics,
                   double max_depth_m)
    : path_(path), max_depth_m_(max_depth_m) {
  // FFmpeg picks the container by the extension, so the partial file keeps it: x.partial.mp4.
  std::filesystem::path partial(path);
  partial.replace_extension(".partial" + partial.extension().string());
  partial_path_ = partial.string();
  const cv::Size size(2 * intrinsics.width_px, intrinsics.height_px);
  writer_.open(partial_path_, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps,
               size, true);
  if (!writer_.isOpened()) {
    throw VideoError("cannot open an MP4 writer at " + partial_path_ +
                     " (OpenCV's FFmpeg backend, codec mp4v; Debian: libopencv-videoio406 with "
                     "libavcodec)");
  }
  canvas_.create(size, CV_8UC3);
}

RunVideo::~RunVideo() {
  if (finished_) return;
  writer_.release();
  std::error_code ignored;
  std::filesystem::remove(partial_path_, ignored);  // an unfinished video is not kept
}

void RunVideo::Add(const RgbdFrame& frame, const FeatureList& detections,
                   const Estimator& estimator) {
  const int w = frame.intrinsics.width_px, h = frame.intrinsics.height_px;
  cv::Mat left = canvas_(cv::Rect(0, 0, w, h)), right = canvas_(cv::Rect(w, 0, w, h));

  // Colour image with a display gain toward a mean grey of 100 (1x to 16x).
  cv::Mat colour = frame.color;
  if (colour.type() == CV_8UC1) cv::cvtColor(colour, colour, cv::COLOR_GRAY2BGR);
  const double mean = MeanGrey(colour);
  const double gain = std::clamp(mean > 0.0 ? 100.0 / mean : 16.0, 1.0, 16.0);
  colour.convertTo(left, CV_8UC3, gain);

  // Depth, colour-mapped; missing depth black.
  DepthPreview(frame.depth, max_depth_m_).copyTo(right);

  for (const Feature& d : detections) {
    cv::circle(left, Pixel(d.uv_px), 4, ModalityColour(d.modality), 1, cv::LINE_AA);
  }
  int tracked = 0;
  for (const TrackedFeature& feature : estimator.TrackedFeatures()) {
    const std::optional<Eigen::Vector2d> uv = feature.Pixel(frame.intrinsics);
    if (!uv) continue;
    ++tracked;
    for (cv::Mat* view : {&left, &right}) {
      cv::circle(*view, Pixel(*uv), 3, ModalityColour(feature.modality), cv::FILLED, cv::LINE_AA);
    }
  }
  char text[128];
  std::snprintf(text, sizeof(text), "t %.1f s  tracked %d  detected %zu  display gain %.1fx",
                ToSeconds(frame.t), tracked, detections.size(), gain);
  Label(left, text, {8, 20});
  Label(left, "visual green, depth blue, multimodal magenta; rings detected, dots tracked",
        {8, h - 10});
  std::snprintf(text, sizeof(text), "depth 0-%.0f m (missing black)", max_depth_m_);
  Label(right, text, {8, 20});
  writer_.write(canvas_);
  ++frames_;
}

int RunVideo::Finish() {
  writer_.release();
  // OpenCV's writer does not report failed writes (a full disk): the MP4 is checked by reading
  // its frame count back, which a truncated file (no index at its end) does not give.
  cv::VideoCapture written(partial_path_, cv::CAP_FFMPEG);
  const double frames_read = written.isOpened() ? written.get(cv::CAP_PROP_FRAME_COUNT) : -1.0;
  if (frames_read != frames_) {
    throw VideoError("cannot write '" + path_ + "': the MP4 holds " +
                     std::to_string(static_cast<long>(frames_read)) + " of " +
                     std::to_string(frames_) + " frames (full disk or file-size limit?)");
  }
  std::filesystem::rename(partial_path_, path_);
  finished_ = true;
  return frames_;
}

}  // namespace dve::cli
