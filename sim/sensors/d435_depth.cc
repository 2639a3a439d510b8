#include "sim/sensors/d435_depth.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "sim/sensors/ziggurat_normal.h"

namespace dve {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// Rounds to the nearest integer (ties to even) for |x| < 2^51 without a branch or a
/// conversion, so that loops using it vectorise: adding 1.5 * 2^52 leaves no fraction bits.
inline double RoundNearest(double x) {
  constexpr double kMagic = 0x1.8p52;
  return (x + kMagic) - kMagic;
}

/// Steps 3 and 5 of the model for one pixel: disparity noise, subpixel and depth quantisation.
/// A pixel with no return (z = 0) gives an infinite disparity and so 0.
struct Measurement {
  double fb;        ///< f B of the stereo pair [px m]
  double sigma_d;   ///< disparity noise [px]
  double step;      ///< disparity step [px], 0 for none
  double inv_step;  ///< 1 / step
  double unit;      ///< depth unit [m]
  double inv_unit;  ///< 1 / unit

  double operator()(double z, double unit_noise) const {
    double disparity = fb / z + sigma_d * unit_noise;
    if (step > 0.0) disparity = RoundNearest(disparity * inv_step) * step;
    return RoundNearest(fb / disparity * inv_unit) * unit;
  }

  /// The whole row in single precision (four pixels per SSE instruction, and float division is
  /// much cheaper than double); branch-free, so the compiler vectorises it. Float keeps the
  /// disparity to 1e-6 px and the depth to 1 um, far below the 1/32 px and 1 mm steps.
  void Row(const float* z, const float* unit_noise, int n, float* out) const {
    constexpr float kMagic = 0x1.8p23f;  // as RoundNearest, for |x| < 2^22
    const auto round = [](float x) { return (x + kMagic) - kMagic; };
    const float fb_f = static_cast<float>(fb), sigma_f = static_cast<float>(sigma_d);
    const float step_f = static_cast<float>(step), inv_step_f = static_cast<float>(inv_step);
    const float unit_f = static_cast<float>(unit), inv_unit_f = static_cast<float>(inv_unit);
    if (step > 0.0) {
      for (int i = 0; i < n; ++i) {
        const float disparity = round((fb_f / z[i] + sigma_f * unit_noise[i]) * inv_step_f) * step_f;
        out[i] = round(fb_f / disparity * inv_unit_f) * unit_f;
      }
    } else {
      for (int i = 0; i < n; ++i) {
        const float disparity = fb_f / z[i] + sigma_f * unit_noise[i];
        out[i] = round(fb_f / disparity * inv_unit_f) * unit_f;
      }
    }
  }
};

}  // namespace

D435DepthModel::D435DepthModel(const DepthNoiseConfig& config) : config_(config) {
  config_.Validate();
  const double sigma = config_.correlation_length_px;
  if (sigma > 0.0) {
    const int radius = static_cast<int>(std::ceil(3.0 * sigma));
    kernel_ = cv::getGaussianKernel(2 * radius + 1, sigma, CV_64F);
    // Smoothing unit white noise with the separable kernel g x g leaves a variance of
    // (sum g_i^2)^2; dividing g by sqrt(sum g_i^2) restores unit variance.
    const double sum_sq = kernel_.dot(kernel_);
    kernel_ = kernel_ / std::sqrt(sum_sq);
    kernel_.convertTo(kernel_, CV_32F);
  }
}

double D435DepthModel::DepthSigma(double z) const {
  return z * z * config_.subpixel_sigma_px / (config_.stereo_focal_px * config_.baseline_m);
}

cv::Mat D435DepthModel::NoiseField(cv::Size size, RandomStream& stream, cv::Mat& white,
                                   cv::Mat& smooth) const {
  const int pad = kernel_.empty() ? 0 : kernel_.rows / 2;
  // Padding by the kernel radius gives border pixels the same statistics as inner ones.
  white.create(size.height + 2 * pad, size.width + 2 * pad, CV_32FC1);
  FillZigguratNormals(white.ptr<float>(0), white.total(), stream);
  if (kernel_.empty()) return white;
  cv::sepFilter2D(white, smooth, CV_32F, kernel_, kernel_, cv::Point(-1, -1), 0.0,
                  cv::BORDER_REPLICATE);
  return smooth(cv::Rect(pad, pad, size.width, size.height));
}

namespace {

/// Buffers reused from frame to frame (one set per thread): fresh multi-megabyte allocations
/// cost a page fault per 4 KiB, more than the model itself.
struct Scratch {
  cv::Mat white, smooth, near_depth, far_depth, no_return_as_far, fate;
  std::vector<double> xs, ys;
  std::vector<float> xs_f;
  std::vector<float> measured_row;
  std::vector<float> grazing_row;
  std::vector<std::uint8_t> artefact_row;
};

/// For pixel c of a row: the dot product of the surface normal with the pixel's ray, and the
/// product of their squared norms. The normal is the cross product of the chords between the
/// back-projected left/right and up/down neighbours.
template <class T>
struct NormalAndRay {
  T dot = 0;
  T norms_sq = 0;
};
template <class T>
inline NormalAndRay<T> SurfaceNormalAndRay(const float* z_up, const float* z_row,
                                           const float* z_down, const T* xs, T yu, T yc, T yd,
                                           int c) {
  const T zl = z_row[c - 1], zr = z_row[c + 1], zu = z_up[c], zd = z_down[c];
  const T xl = xs[c - 1], xr = xs[c + 1], xc = xs[c];
  const T au_x = xr * zr - xl * zl, au_y = yc * (zr - zl), au_z = zr - zl;
  const T av_x = xc * (zd - zu), av_y = yd * zd - yu * zu, av_z = zd - zu;
  const T n_x = au_y * av_z - au_z * av_y;
  const T n_y = au_z * av_x - au_x * av_z;
  const T n_z = au_x * av_y - au_y * av_x;
  return {n_x * xc + n_y * yc + n_z,
          (n_x * n_x + n_y * n_y + n_z * n_z) * (xc * xc + yc * yc + T(1))};
}

/// Step 2's test for the inner pixels 1 .. n-2 of one row, branch-free so that it vectorises:
/// out[c] > 0 when the angle between normal and ray exceeds the start angle, compared as
/// squares (cos^2 start |n|^2 |ray|^2 - (n . ray)^2) so that no square root is needed. In
/// float, four pixels an instruction: its 1e-7 relative error moves the start angle by less
/// than 1e-5 deg. Pixels with a neighbour that has no return get a meaningless value; the
/// caller checks them.
void GrazingRow(const float* z_up, const float* z_row, const float* z_down, const float* xs,
                float yu, float yc, float yd, float cos_start_sq, int n, float* out) {
  for (int c = 1; c + 1 < n; ++c) {
    const NormalAndRay<float> nr = SurfaceNormalAndRay(z_up, z_row, z_down, xs, yu, yc, yd, c);
    out[c] = cos_start_sq * nr.norms_sq - nr.dot * nr.dot;
  }
}

/// The first index >= c below n whose flag is set, else n. Skips eight clear flags at a time:
/// most pixels have no artefact, and a branch per pixel would cost more than the pass above.
inline int NextFlagged(const std::uint8_t* flags, int c, int n) {
  for (; c + 8 <= n; c += 8) {
    std::uint64_t word;
    std::memcpy(&word, flags + c, sizeof word);
    if (word != 0) break;
  }
  while (c < n && flags[c] == 0) ++c;
  return c;
}

/// What decides the fate of a pixel without artefacts (steps 3 to 5), as floats.
struct Validity {
  bool left_band;
  float band_fb;  ///< fx B [px m]: the left band is u < fx B / z - 1/2
  float min_range, max_range;
  float jump;  ///< edge_jump_fraction
};

/// Fate and output of every pixel of a row as if it had no artefact, branch-free so that it
/// vectorises; artefact[c] = 1 marks the pixels with a return that are on a discontinuity or
/// beyond the grazing start angle, which the caller then redoes one by one. Most pixels have
/// no artefact, so this pass is the whole cost for them.
void ValidRow(const Validity& v, const float* z, const float* measured, const float* near,
              const float* far, const float* grazing, int n, float* out, std::uint8_t* fate,
              std::uint8_t* artefact) {
  // Written with all-ones/all-zeros integer masks instead of conditions: GCC vectorises
  // that, not a chain of ?: (control flow).
  constexpr std::int32_t kNone = int(DepthPixelFate::kNoReturn);
  constexpr std::int32_t kOut = int(DepthPixelFate::kOutOfRange);
  constexpr std::int32_t kBand = int(DepthPixelFate::kLeftBand);
  static_assert(int(DepthPixelFate::kValid) == 0, "a valid pixel has no fate bits");
  const auto mask = [](bool b) { return -static_cast<std::int32_t>(b); };
  // The limits in locals: the stores below could alias `v`, which would force reloads.
  const std::int32_t band_on = mask(v.left_band);
  const float band_fb = v.band_fb, min_range = v.min_range, max_range = v.max_range;
  const float jump = v.jump;
  for (int c = 0; c < n; ++c) {
    const float zc = z[c], mc = measured[c];
    const std::int32_t hit = mask(zc > 0.0f);
    const std::int32_t band = band_on & mask((static_cast<float>(c) + 0.5f) * zc < band_fb);
    const std::int32_t in_range = mask((mc >= min_range) & (mc <= max_range));
    // No return, else the band, else out of range, else valid.
    fate[c] = static_cast<std::uint8_t>((~hit & kNone) | (hit & band & kBand) |
                                        (hit & ~band & ~in_range & kOut));
    std::int32_t out_bits;  // the measured depth where valid, else +0.0f (all bits zero)
    std::memcpy(&out_bits, &mc, sizeof out_bits);
    out_bits &= hit & ~band & in_range;
    std::memcpy(&out[c], &out_bits, sizeof out_bits);
  }
  // A loop of its own: with these loads in the loop above, GCC 12 vectorises neither.
  for (int c = 0; c < n; ++c) {
    const bool edge = far[c] - near[c] > jump * near[c];
    artefact[c] = static_cast<std::uint8_t>((z[c] > 0.0f) & (edge | (grazing[c] > 0.0f)));
  }
}

}  // namespace

cv::Mat D435DepthModel::Apply(const cv::Mat& true_depth, const CameraIntrinsics& k,
                              RandomStream& stream, cv::Mat* fate_out) const {
  cv::Mat depth;
  Apply(true_depth, k, stream, depth, fate_out);
  return depth;
}

void D435DepthModel::Apply(const cv::Mat& true_depth, const CameraIntrinsics& k,
                           RandomStream& stream, cv::Mat& out, cv::Mat* fate_out) const {
  if (true_depth.type() != CV_32FC1) {
    throw std::invalid_argument("D435DepthModel::Apply: the depth image must be CV_32FC1, got type " +
                                std::to_string(true_depth.type()));
  }
  const int rows = true_depth.rows;
  const int cols = true_depth.cols;
  thread_local Scratch scratch;
  const cv::Mat noise = NoiseField(true_depth.size(), stream, scratch.white, scratch.smooth);
  // Nearest and farthest valid depth of each 3x3 neighbourhood (pixels with no return left
  // out: they count as infinitely far for the nearest and as 0 for the farthest).
  cv::Mat& far_depth = scratch.far_depth;
  cv::Mat& near_depth = scratch.near_depth;
  cv::dilate(true_depth, far_depth, cv::Mat());
  scratch.no_return_as_far.create(true_depth.size(), CV_32FC1);
  for (int r = 0; r < rows; ++r) {
    const float* z = true_depth.ptr<float>(r);
    float* z_or_far = scratch.no_return_as_far.ptr<float>(r);
    for (int c = 0; c < cols; ++c) z_or_far[c] = z[c] > 0.0f ? z[c] : std::numeric_limits<float>::max();
  }
  cv::erode(scratch.no_return_as_far, near_depth, cv::Mat());

  out.create(true_depth.size(), CV_32FC1);  // every pixel is written below
  // The fates are needed whether or not the caller wants them: without a caller's buffer, a
  // scratch one (a fresh 300 kB image a frame costs page faults).
  cv::Mat& fate = fate_out != nullptr ? *fate_out : scratch.fate;
  fate.create(true_depth.size(), CV_8UC1);
  scratch.xs.resize(cols);
  scratch.ys.resize(rows);
  double* const xs = scratch.xs.data();  // normalised image coordinates of columns and rows
  double* const ys = scratch.ys.data();
  for (int c = 0; c < cols; ++c) xs[c] = (c - k.cx) / k.fx;
  scratch.xs_f.assign(xs, xs + cols);
  for (int r = 0; r < rows; ++r) ys[r] = (r - k.cy) / k.fy;

  // Configuration in locals: the compiler cannot keep members in registers across the byte
  // stores below.
  const double fb = config_.stereo_focal_px * config_.baseline_m;
  const double band_fb = k.fx * config_.baseline_m;  // the band in the image's own pixels
  const double step = config_.disparity_step_px;
  const Measurement measure{fb,   config_.subpixel_sigma_px, step, step > 0.0 ? 1.0 / step : 0.0,
                            config_.depth_unit_m, 1.0 / config_.depth_unit_m};
  const bool left_band = config_.left_band;
  const double min_range = config_.min_range_m;
  const double max_range = config_.max_range_m;
  const double start_rad = config_.grazing_hole_start_deg * kDegToRad;
  const double cos_start = std::cos(start_rad);
  const double cos_start_sq = cos_start * cos_start;
  const double p_drop = config_.edge_dropout_probability;
  const double p_fly = config_.flying_pixel_probability;
  const double jump = config_.edge_jump_fraction;
  // RandomStream::Uniform01, inline.
  const auto uniform = [&stream] {
    return static_cast<double>(static_cast<std::int64_t>(stream.NextU64() >> 11)) * 0x1.0p-53;
  };
  scratch.measured_row.resize(cols);
  float* const measured_row = scratch.measured_row.data();
  scratch.grazing_row.resize(cols);
  float* const grazing_row = scratch.grazing_row.data();

  scratch.artefact_row.resize(cols);
  std::uint8_t* const artefact_row = scratch.artefact_row.data();
  const Validity validity{left_band, static_cast<float>(band_fb), static_cast<float>(min_range),
                          static_cast<float>(max_range), static_cast<float>(jump)};

  for (int r = 0; r < rows; ++r) {
    const float* z_row = true_depth.ptr<float>(r);
    const float* z_up = true_depth.ptr<float>(std::max(r - 1, 0));
    const float* z_down = true_depth.ptr<float>(std::min(r + 1, rows - 1));
    const float* near_row = near_depth.ptr<float>(r);
    const float* far_row = far_depth.ptr<float>(r);
    const float* n_row = noise.ptr<float>(r);
    float* o_row = out.ptr<float>(r);
    std::uint8_t* f_row = fate.ptr<std::uint8_t>(r);
    const bool inner_row = r > 0 && r + 1 < rows;
    const double yc = ys[r];
    const double yu = ys[std::max(r - 1, 0)], yd = ys[std::min(r + 1, rows - 1)];
    measure.Row(z_row, n_row, cols, measured_row);
    // Border pixels have no normal: never grazing.
    if (inner_row) {
      GrazingRow(z_up, z_row, z_down, scratch.xs_f.data(), static_cast<float>(yu),
                 static_cast<float>(yc), static_cast<float>(yd),
                 static_cast<float>(cos_start_sq), cols, grazing_row);
      grazing_row[0] = grazing_row[cols - 1] = -1.0f;
    } else {
      std::fill(grazing_row, grazing_row + cols, -1.0f);
    }
    ValidRow(validity, z_row, measured_row, near_row, far_row, grazing_row, cols, o_row, f_row,
             artefact_row);
    // The few pixels with an artefact, in raster order (the order of the uniform draws).
    for (int c = NextFlagged(artefact_row, 0, cols); c < cols;
         c = NextFlagged(artefact_row, c + 1, cols)) {
      double z = z_row[c];
      DepthPixelFate outcome = DepthPixelFate::kValid;
      const double z_near = near_row[c], z_far = far_row[c];
      if (z_far - z_near > jump * z_near) {
        // 1. Discontinuity.
        const double u = uniform();
        if (u < p_drop) {
          outcome = DepthPixelFate::kEdgeDropout;
        } else if (u < p_drop + p_fly) {
          outcome = DepthPixelFate::kFlyingPixel;
          z = z_near + (u - p_drop) / p_fly * (z_far - z_near);
        }
      } else if (z_row[c - 1] > 0.0f && z_row[c + 1] > 0.0f && z_up[c] > 0.0f &&
                 z_down[c] > 0.0f) {
        // 2. Grazing angle (GrazingRow put this pixel beyond the start; border pixels never
        // are): a hole when u < 1 - cos(angle) / cos(start), i.e. |n . ray| < (1 - u)
        // cos(start) |n| |ray|, compared as squares.
        const NormalAndRay<double> nr =
            SurfaceNormalAndRay(z_up, z_row, z_down, xs, yu, yc, yd, c);
        const double keep = 1.0 - uniform();
        if (nr.dot * nr.dot < keep * keep * cos_start_sq * nr.norms_sq) {
          outcome = DepthPixelFate::kGrazingHole;
        }
      }
      if (outcome == DepthPixelFate::kValid) continue;  // ValidRow's result stands
      // 3. and 5. Noise and quantisation: ValidRow's, again for a flying pixel.
      const double z_measured =
          outcome == DepthPixelFate::kFlyingPixel ? measure(z, n_row[c]) : measured_row[c];
      // 4. Validity.
      if (f_row[c] == std::uint8_t(DepthPixelFate::kLeftBand)) {  // ValidRow's band test
        outcome = DepthPixelFate::kLeftBand;
      } else if (outcome == DepthPixelFate::kFlyingPixel &&
                 !(z_measured >= min_range && z_measured <= max_range)) {
        outcome = DepthPixelFate::kOutOfRange;
      }
      f_row[c] = std::uint8_t(outcome);
      o_row[c] = outcome == DepthPixelFate::kFlyingPixel ? static_cast<float>(z_measured) : 0.0f;
    }
  }
}

}  // namespace dve
