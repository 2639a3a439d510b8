#include "estimator/features/brand_descriptor.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "estimator/core/assert.h"
#include "estimator/core/vector_clones.h"
#include "estimator/features/valid_depth_smoothing.h"

namespace dve {
namespace {

/// du[i] = round(c x[i] - s y[i]), dv[i] = round(s x[i] + c y[i]) for i < n, halves rounded up.
/// A loop of its own, on pointers that alias nothing else, so that it vectorises: beyond 2 m
/// the pattern scale changes from candidate to candidate, and every describe rotates anew.
DVE_VECTOR_CLONES
void RotateAndRound(const double* __restrict x, const double* __restrict y, int n, double c,
                    double s, int* __restrict du, int* __restrict dv) {
  // floor(v) for |v| < 2^31 (std::floor needs SSE4.1).
  const auto floor_to_int = [](double v) {
    const int t = static_cast<int>(v);
    return t - static_cast<int>(static_cast<double>(t) > v);
  };
  for (int i = 0; i < n; ++i) {
    du[i] = floor_to_int(c * x[i] - s * y[i] + 0.5);
    dv[i] = floor_to_int(s * x[i] + c * y[i] + 0.5);
  }
}

}  // namespace

BrandExtractor::BrandExtractor(const BrandConfig& config, const BrandPattern& pattern)
    : config_(config), pattern_(pattern) {
  config_.Validate();
  cos_normal_angle_ = std::cos(config_.normal_angle_deg * M_PI / 180.0);
  for (int i = 0; i < kBrandPairCount; ++i) {
    pattern_x_[2 * i] = pattern_[i].x1, pattern_y_[2 * i] = pattern_[i].y1;
    pattern_x_[2 * i + 1] = pattern_[i].x2, pattern_y_[2 * i + 1] = pattern_[i].y2;
  }
  patch_test_ = config_.visual_test != "pixel";
  const int side = 2 * config_.patch_half_size_px + 1;
  inverse_area_.resize(side * side + 1);
  for (int area = 1; area <= side * side; ++area) inverse_area_[area] = 1.0 / area;
  dark_noise_dn_ = config_.visual_test == "patch_mean_dark_noise" ? config_.dark_noise_intensity
                                                                  : 0.0;
}

void BrandExtractor::SetFrame(const cv::Mat& gray, const cv::Mat& depth,
                              const CameraIntrinsics& intrinsics) {
  DVE_DEMAND(gray.type() == CV_8UC1 && depth.type() == CV_32FC1);
  DVE_DEMAND(gray.size() == depth.size());
  gray_ = gray;
  depth_ = depth;
  oriented_.clear();
  intrinsics_ = intrinsics;
  const double inv_fx = 1.0 / intrinsics.fx, inv_fy = 1.0 / intrinsics.fy;
  ray_x_.resize(gray.cols);
  ray_y_.resize(gray.rows);
  for (int u = 0; u < gray.cols; ++u) ray_x_[u] = (u - intrinsics.cx) * inv_fx;
  for (int v = 0; v < gray.rows; ++v) ray_y_[v] = (v - intrinsics.cy) * inv_fy;
  if (patch_test_) cv::integral(gray, integral_, CV_32S);
  if (sample_cache_.size() != gray.total() || ++frame_stamp_ == 0) {
    sample_cache_.assign(gray.total(), Sample{});
    sample_stamp_.assign(gray.total(), 0);
    frame_stamp_ = 1;
  }

  const int h = config_.depth_smoothing_half_size_px;
  if (h == 0) {
    smooth_depth_ = depth;
    return;
  }
  SmoothValidDepth(depth, h, smooth_depth_);
}

// inline: these run for each of the 512 samples of a keypoint, from Describe only.
inline double BrandExtractor::PatchIntensity(int u, int v) const {
  if (!patch_test_) return gray_.at<std::uint8_t>(v, u);
  const int h = config_.patch_half_size_px;
  const int u0 = std::max(u - h, 0), u1 = std::min(u + h + 1, gray_.cols);
  const int v0 = std::max(v - h, 0), v1 = std::min(v + h + 1, gray_.rows);
  const int sum = integral_.at<int>(v1, u1) - integral_.at<int>(v0, u1) -
                  integral_.at<int>(v1, u0) + integral_.at<int>(v0, u0);
  const double mean = static_cast<double>(sum) * inverse_area_[(u1 - u0) * (v1 - v0)];
  return std::max(0.0, mean - dark_noise_dn_);
}

inline bool BrandExtractor::PointAndNormal(int u, int v, Eigen::Vector3d& point,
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
  const double xu = ray_x_[u], yv = ray_y_[v];
  const double xl = ray_x_[u - k], xr = ray_x_[u + k];
  const double yu = ray_y_[v - k], yd = ray_y_[v + k];
  // Scalars until the end: Eigen's temporaries go through the stack as two halves that are
  // read back as one, which stalls store forwarding on every sample.
  const double px = xu * z, py = yv * z, pz = z;
  const double au_x = xr * zr - xl * zl, au_y = yv * (zr - zl), au_z = zr - zl;
  const double av_x = xu * (zd - zu), av_y = yd * zd - yu * zu, av_z = zd - zu;
  // n = along_u x along_v
  double nx = au_y * av_z - au_z * av_y;
  double ny = au_z * av_x - au_x * av_z;
  double nz = au_x * av_y - au_y * av_x;
  const double norm_sq = nx * nx + ny * ny + nz * nz;
  if (!(norm_sq > 0.0)) return false;
  // One division instead of three (this runs for every sampled pixel): the normal may move by
  // an ulp, and no test of it sits that close to its threshold in the scenarios' frames.
  const double inv_norm = 1.0 / std::sqrt(norm_sq);
  nx *= inv_norm, ny *= inv_norm, nz *= inv_norm;
  if (nx * px + ny * py + nz * pz > 0.0) nx = -nx, ny = -ny, nz = -nz;  // toward the camera
  point = Eigen::Vector3d(px, py, pz);
  normal = Eigen::Vector3d(nx, ny, nz);
  return true;
}

inline void BrandExtractor::ComputeSample(std::size_t index, int u, int v) const {
  if (sample_stamp_[index] == frame_stamp_) return;  // a pixel that a describe samples twice
  sample_stamp_[index] = frame_stamp_;
  Sample& sample = sample_cache_[index];
  sample.intensity = static_cast<float>(PatchIntensity(u, v));
  Eigen::Vector3d point;
  if (PointAndNormal(u, v, point, sample.normal)) {
    sample.depth_m = static_cast<float>(point.z());  // the smoothed float, exactly
  } else {
    sample.normal = Eigen::Vector3d::Zero();
    sample.depth_m = 0.0f;
  }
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

void BrandExtractor::PairTests(const std::uint32_t* pixel, const int* u, const int* v,
                               BrandResult& out) const {
  // Each comparison is a coin flip to the branch predictor, so the bits are packed into words
  // without branches (& rather than &&: every operand is defined, missing normals are zero).
  constexpr int kWordBits = 64;
  std::array<std::uint64_t, kBrandPairCount / kWordBits> visual{}, depth{};
  const auto point = [this](const Sample& sample, int su, int sv) {
    const double z = sample.depth_m;  // back-projected as PointAndNormal does
    return Eigen::Vector3d(ray_x_[su] * z, ray_y_[sv] * z, z);
  };
  for (int i = 0; i < kBrandPairCount; ++i) {
    const int ia = 2 * i, ib = 2 * i + 1;
    const Sample& a = sample_cache_[pixel[ia]];
    const Sample& b = sample_cache_[pixel[ib]];
    const bool visual_bit = a.intensity < b.intensity;
    const bool depth_bit =
        (a.depth_m > 0.0f) & (b.depth_m > 0.0f) &
        (a.normal.dot(b.normal) <= cos_normal_angle_) &
        ((point(a, u[ia], v[ia]) - point(b, u[ib], v[ib])).dot(a.normal - b.normal) < 0.0);
    visual[i / kWordBits] |= std::uint64_t{visual_bit} << (i % kWordBits);
    depth[i / kWordBits] |= std::uint64_t{depth_bit} << (i % kWordBits);
  }
  for (int w = kBrandPairCount / kWordBits - 1; w >= 0; --w) {
    out.visual_bits = (out.visual_bits << kWordBits) | Descriptor256(visual[w]);
    out.depth_bits = (out.depth_bits << kWordBits) | Descriptor256(depth[w]);
  }
  out.descriptor = out.visual_bits | out.depth_bits;
}

cv::Point BrandExtractor::NearestPixel(const Eigen::Vector2d& uv_px) const {
  DVE_DEMAND(!gray_.empty());
  return {std::clamp(static_cast<int>(std::lround(uv_px.x())), 0, gray_.cols - 1),
          std::clamp(static_cast<int>(std::lround(uv_px.y())), 0, gray_.rows - 1)};
}

BrandResult BrandExtractor::Describe(const Eigen::Vector2d& uv_px) const {
  return DescribeAt(NearestPixel(uv_px), nullptr);
}

BrandResult BrandExtractor::DescribeOriented(const Eigen::Vector2d& uv_px,
                                             double angle_rad) const {
  const cv::Point pixel = NearestPixel(uv_px);
  OrientedKey key{static_cast<std::uint32_t>(pixel.y * gray_.cols + pixel.x), 0};
  std::memcpy(&key.angle_bits, &angle_rad, sizeof key.angle_bits);
  const auto [entry, inserted] = oriented_.try_emplace(key);
  if (inserted) entry->second = DescribeAt(pixel, &angle_rad);
  return entry->second;
}

const BrandExtractor::SampleOffsetTable& BrandExtractor::SampleOffsets(double c,
                                                                      double s) const {
  if (c == offsets_c_ && s == offsets_s_) return sample_offsets_;
  offsets_c_ = c, offsets_s_ = s;
  // Round to nearest (BRAND truncated, research notes 1.3).
  RotateAndRound(pattern_x_.data(), pattern_y_.data(), 2 * kBrandPairCount, c, s,
                 sample_offsets_.du.data(), sample_offsets_.dv.data());
  return sample_offsets_;
}

BrandResult BrandExtractor::DescribeAt(cv::Point pixel, const double* angle_rad) const {
  const int cols = gray_.cols, rows = gray_.rows;
  const int u = pixel.x, v = pixel.y;
  BrandResult out;
  const float z = depth_.at<float>(v, u);
  out.depth_m = z > 0.0f ? z : 0.0;
  out.scale = config_.PatternScale(out.depth_m);
  out.angle_rad =
      angle_rad != nullptr ? *angle_rad : Orientation(u, v, out.scale, out.depth_m);

  const double c = std::cos(out.angle_rad) * out.scale, s = std::sin(out.angle_rad) * out.scale;
  const auto& offsets = SampleOffsets(c, s);
  // All 512 sample pixels first, noting without a branch those not yet cached: the cache
  // lines of the lookups then load side by side, where a branch on each one (mispredicted at
  // every missing sample) would wait for them in turn. Then the missing samples, then the 256
  // tests.
  constexpr int kSamples = 2 * kBrandPairCount;
  std::array<std::uint32_t, kSamples> sample_index, missing;
  std::array<int, kSamples> su, sv;
  int missing_count = 0;
  for (int i = 0; i < kSamples; ++i) {
    su[i] = std::clamp(u + offsets.du[i], 0, cols - 1);
    sv[i] = std::clamp(v + offsets.dv[i], 0, rows - 1);
    sample_index[i] = static_cast<std::uint32_t>(sv[i] * cols + su[i]);
    missing[missing_count] = static_cast<std::uint32_t>(i);
    missing_count += sample_stamp_[sample_index[i]] != frame_stamp_;
  }
  // By sample, so that the pixel's column and row need no division of its index.
  for (int k = 0; k < missing_count; ++k) {
    const std::uint32_t i = missing[k];
    ComputeSample(sample_index[i], su[i], sv[i]);
  }
  PairTests(sample_index.data(), su.data(), sv.data(), out);
  return out;
}

}  // namespace dve
