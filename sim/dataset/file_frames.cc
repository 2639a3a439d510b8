#include "sim/dataset/file_frames.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>

#include "sim/dataset/dataset_files.h"

namespace dve::dataset {

void ExpectImageSize(const cv::Mat& image, const CameraIntrinsics& k, const std::string& where) {
  if (image.cols != k.width_px || image.rows != k.height_px) {
    throw DatasetError(where + ": the image is " + std::to_string(image.cols) + "x" +
                       std::to_string(image.rows) + ", the calibration says " +
                       std::to_string(k.width_px) + "x" + std::to_string(k.height_px));
  }
}

void ExpectFiniteImu(const ImuSample& s, const std::string& where) {
  if (!s.w_WI_I.allFinite() || !s.f_I.allFinite()) {
    throw DatasetError(where + ": the IMU sample is not finite");
  }
}

RgbdFrame LoadFramePair(const FramePaths& paths, TimeNs t, const CameraIntrinsics& intrinsics,
                        double depth_units_per_metre) {
  const auto read = [](const std::filesystem::path& path, int flags, const std::string& where) {
    cv::Mat image;
    if (std::filesystem::is_regular_file(path)) image = cv::imread(path.string(), flags);
    if (image.empty()) {
      throw DatasetError(where + ": cannot read the image '" + path.string() + "'");
    }
    return image;
  };
  RgbdFrame frame;
  frame.t = t;
  frame.intrinsics = intrinsics;
  frame.color = read(paths.color, cv::IMREAD_COLOR, paths.color_where);
  ExpectImageSize(frame.color, intrinsics, paths.color_where + ": " + paths.color.string());
  const cv::Mat units = read(paths.depth, cv::IMREAD_UNCHANGED, paths.depth_where);
  if (units.type() != CV_16UC1) {
    throw DatasetError(paths.depth_where + ": " + paths.depth.string() +
                       ": depth must be a 16-bit single-channel PNG");
  }
  ExpectImageSize(units, intrinsics, paths.depth_where + ": " + paths.depth.string());
  frame.depth = DepthFromUnits(units, depth_units_per_metre);
  return frame;
}

}  // namespace dve::dataset
