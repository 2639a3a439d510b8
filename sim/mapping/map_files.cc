#include "sim/mapping/map_files.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sim/output/atomic_file.h"

namespace dve::mapping {
namespace {

// PLY's binary_little_endian floats, whatever the host's byte order.
void AppendFloat(std::string& bytes, double value) {
  const float f = static_cast<float>(value);
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>(bits >> (8 * i) & 0xff));
}

// Error [m] -> RGB of the turbo colour scale over [0, full_scale_m].
cv::Mat TurboColours(const std::vector<double>& error_m, double full_scale_m) {
  cv::Mat levels(1, static_cast<int>(error_m.size()), CV_8UC1);
  for (std::size_t i = 0; i < error_m.size(); ++i) {
    const double share = std::isfinite(error_m[i]) ? error_m[i] / full_scale_m : 1.0;
    levels.at<std::uint8_t>(0, static_cast<int>(i)) =
        static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(share, 0.0, 1.0)));
  }
  cv::Mat bgr;
  if (!error_m.empty()) cv::applyColorMap(levels, bgr, cv::COLORMAP_TURBO);
  return bgr;
}

}  // namespace

void WriteErrorPly(const std::string& path, const std::vector<Eigen::Vector3d>& points_W,
                   const std::vector<double>& error_m, double voxel_m) {
  if (points_W.size() != error_m.size()) {
    throw std::invalid_argument(path + ": " + std::to_string(points_W.size()) + " points but " +
                                std::to_string(error_m.size()) + " errors");
  }
  const double full_scale_m = kErrorColourFullScaleVoxels * voxel_m;
  const cv::Mat bgr = TurboColours(error_m, full_scale_m);
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\n"
      "comment dve-harness map: voxel centres in W [m], coloured by error (turbo, 0 to " +
      std::to_string(full_scale_m) + " m), error -1 where there was nothing to compare with\n"
      "element vertex " + std::to_string(points_W.size()) + "\n"
      "property float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      "property float error\nend_header\n";
  bytes.reserve(bytes.size() + points_W.size() * 19);
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) AppendFloat(bytes, points_W[i][axis]);
    const cv::Vec3b colour = bgr.at<cv::Vec3b>(0, static_cast<int>(i));
    for (int channel = 2; channel >= 0; --channel) bytes.push_back(static_cast<char>(colour[channel]));
    AppendFloat(bytes, std::isfinite(error_m[i]) ? error_m[i] : -1.0);
  }
  WriteFileAtomically(path, bytes);
}

}  // namespace dve::mapping
