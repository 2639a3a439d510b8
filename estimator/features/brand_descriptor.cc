#include "estimator/features/brand_descriptor.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "estimator/core/assert.h"

namespace dve {

BrandExtractor::BrandExtractor(const BrandConfig& config, const BrandPattern& pattern)
    : config_(config), pattern_(pattern) {
  config_.Validate();
  cos_normal_angle_ = std::cos(config_.normal_angle_deg * M_PI / 180.0);
  patch_test_ = config_.visual_test == "patch_mean_dark_noise";
}

void BrandExtractor::SetFrame(const cv::Mat& gray, const cv::Mat& depth,
                              const CameraIntrinsics& intrinsics) {
  DVE_DEMAND(gray.type() == CV_8UC1 && depth.type() == CV_32FC1);
  DVE_DEMAND(gray.size() == depth.size());
  gray_ = gray;
  depth_ = depth;
  intrinsics_ = intrinsics;
  inv_fx_ = 1.0 / intrinsics.fx;
  inv_fy_ = 1.0 / intrinsics.fy;
  if (patch_test_) cv::integral(gray, integral_, CV_32S);

  const int h = config_.depth_smoothing_half_size_px;
  if (h == 0) {
    smooth_depth_ = depth;
    return;
  }
  // Box smoothing that refuses to mix in invalid pixels: a box that holds any invalid pixel
  // gives 0 (invalid), so normals never lean toward the 0 of a hole. Beyond the image border
  // the edge pixels are repeated.
  const cv::Size box(2 * h + 1, 2 * h + 1);
  cv::compare(depth, 0.0, invalid_, cv::CMP_LE);
  cv::dilate(invalid_, invalid_near_, cv::getStructuringElement(cv::MORPH_RECT, box));
  cv::boxFilter(depth, smooth_depth_, CV_32F, box, cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
  smooth_depth_.setTo(0.0f, invalid_near_);
}

double BrandExtractor::PatchIntensity(int u, int v) const {
  if (!patch_test_) return gray_.at<std::uint8_t>(v, u);
  const int h = config_.patch_half_size_px;
  const int u0 = std::max(u - h, 0), u1 = std::min(u + h + 1, gray_.cols);
  const int v0 = std::max(v - h, 0), v1 = std::min(v + h + 1, gray_.rows);
  const int sum = integral_.at<int>(v1, u1) - integral_.at<int>(v0, u1) -
                  integral_.at<int>(v1, u0) + integral_.at<int>(v0, u0);
  const double mean = static_cast<double>(sum) / ((u1 - u0) * (v1 - v0));
  return std::max(0.0, mean - config_.dark_noise_intensity);
}

bool BrandExtractor::PointAndNormal(int u, int v, Eigen::Vector3d& point,
                                    Eigen::Vector3d& normal) const {
  const int k = config_.normal_step_px;
  if (u - k < 0 || v - k < 0 || u + k >= smooth_depth_.cols || v + k >= smooth_depth_.rows) {
    return false;
  }
  const float* row = smooth_depth_.ptr<float>(v);
  const double z = row[u], zl = row[u - k], zr = row[u + k];
  const double zu = smooth_depth_.ptr<float>(v - k)[u], zd = smooth_depth_.ptr<float>(v + k)[u];
  if (!(z > 0.0 && zl > 0.0 && zr > 0.0 && zu > 0.0 && zd > 0.0)) return false;
  // Back-projection x = (u - cx) z / fx, y = (v - cy) z / fy, written out: this runs 512 times
  // per keypoint.
  const double xu = (u - intrinsics_.cx) * inv_fx_, yv = (v - intrinsics_.cy) * inv_fy_;
  const double xl = (u - k - intrinsics_.cx) * inv_fx_, xr = (u + k - intrinsics_.cx) * inv_fx_;
  const double yu = (v - k - intrinsics_.cy) * inv_fy_, yd = (v + k - intrinsics_.cy) * inv_fy_;
  point = Eigen::Vector3d(xu * z, yv * z, z);
  const Eigen::Vector3d along_u(xr * zr - xl * zl, yv * (zr - zl), zr - zl);
  const Eigen::Vector3d along_v(xu * (zd - zu), yd * zd - yu * zu, zd - zu);
  normal = along_u.cross(along_v);
  const double norm_sq = normal.squaredNorm();
  if (!(norm_sq > 0.0)) return false;
  normal /= std::sqrt(norm_sq);
  if (normal.dot(point) > 0.0) normal = -normal;  // toward the camera
  return true;
}

double BrandExtractor::Orientation(int u, int v, double scale, double keypoint_depth_m) const {
  const int radius = std::max(2, static_cast<int>(std::lround(config_.orientation_radius_px * scale)));
  const double max_offset = config_.orientation_max_depth_offset_m;
  double visual_mass = 0.0, visual_x = 0.0, visual_y = 0.0;
  double depth_count = 0.0, depth_x = 0.0, depth_y = 0.0;
  for (int dv = -radius; dv <= radius; ++dv) {
    const int vv = v + dv;
    if (vv < 0 || vv >= gray_.rows) continue;
    const std::uint8_t* gray_row = gray_.ptr<std::uint8_t>(vv);
    const float* depth_row = depth_.ptr<float>(vv);
    const int half_width = static_cast<int>(std::sqrt(double(radius * radius - dv * dv)));
    for (int du = -half_width; du <= half_width; ++du) {
      const int uu = u + du;
      if (uu < 0 || uu >= gray_.cols) continue;
      const double w = std::max(0.0, gray_row[uu] - config_.dark_noise_intensity);
      visual_mass += w;
      visual_x += w * du;
      visual_y += w * dv;
      if (keypoint_depth_m > 0.0 && depth_row[uu] > 0.0f) {
        const double offset = std::clamp(depth_row[uu] - keypoint_depth_m, -max_offset, max_offset);
        depth_count += 1.0;
        depth_x += offset * du;
        depth_y += offset * dv;
      }
    }
  }
  double x = 0.0, y = 0.0;
  if (visual_mass > 0.0) {
    x += visual_x / visual_mass;
    y += visual_y / visual_mass;
  }
  if (depth_count > 0.0) {
    // In units of the clip: a full-clip step over half the disc gives an offset of about r / 2,
    // while the float-level depth ripple of a flat surface gives next to nothing.
    const double norm = config_.orientation_depth_weight / (depth_count * max_offset);
    x += depth_x * norm;
    y += depth_y * norm;
  }
  return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x);
}

BrandResult BrandExtractor::Describe(const Eigen::Vector2d& uv_px) const {
  DVE_DEMAND(!gray_.empty());
  const int cols = gray_.cols, rows = gray_.rows;
  const int u = std::clamp(static_cast<int>(std::lround(uv_px.x())), 0, cols - 1);
  const int v = std::clamp(static_cast<int>(std::lround(uv_px.y())), 0, rows - 1);
  BrandResult out;
  const float z = depth_.at<float>(v, u);
  out.depth_m = z > 0.0f ? z : 0.0;
  out.scale = config_.PatternScale(out.depth_m);
  out.angle_rad = Orientation(u, v, out.scale, out.depth_m);

  const double c = std::cos(out.angle_rad) * out.scale, s = std::sin(out.angle_rad) * out.scale;
  // Round to nearest (BRAND truncated, research notes 1.3); floor(x + 0.5) inlines, lround
  // is a library call.
  const auto sample = [&](int x, int y, int& su, int& sv) {
    su = std::clamp(u + static_cast<int>(std::floor(c * x - s * y + 0.5)), 0, cols - 1);
    sv = std::clamp(v + static_cast<int>(std::floor(s * x + c * y + 0.5)), 0, rows - 1);
  };
  for (int i = 0; i < kBrandPairCount; ++i) {
    const BrandPair& pair = pattern_[i];
    int u1, v1, u2, v2;
    sample(pair.x1, pair.y1, u1, v1);
    sample(pair.x2, pair.y2, u2, v2);
    if (PatchIntensity(u1, v1) < PatchIntensity(u2, v2)) out.visual_bits.set(i);
    Eigen::Vector3d p1, n1, p2, n2;
    if (PointAndNormal(u1, v1, p1, n1) && PointAndNormal(u2, v2, p2, n2) &&
        n1.dot(n2) <= cos_normal_angle_ && (p1 - p2).dot(n1 - n2) < 0.0) {
      out.depth_bits.set(i);
    }
  }
  out.descriptor = out.visual_bits | out.depth_bits;
  return out;
}

}  // namespace dve
