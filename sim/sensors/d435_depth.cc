#include "sim/sensors/d435_depth.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "estimator/core/vector_clones.h"
#include "sim/random/four_lane_stream.h"
#include "sim/sensors/smallest_to_the_right.h"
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
  double fb;           ///< f B of the stereo pair [px m]
  double fb_reported;  ///< (1 + e) f B: what the unit's scale error makes of it [px m]
  double sigma_d;      ///< disparity noise [px]
  double step;         ///< disparity step [px], 0 for none
  double inv_step;     ///< 1 / step
  double unit;         ///< depth unit [m]
  double inv_unit;     ///< 1 / unit

  double operator()(double z, double unit_noise, double static_offset) const {
    double disparity = fb / z + sigma_d * unit_noise + static_offset;
    if (step > 0.0) disparity = RoundNearest(disparity * inv_step) * step;
    return RoundNearest(fb_reported / disparity * inv_unit) * unit;
  }

  /// The whole row in single precision (four or eight pixels an instruction, and float division
  /// is much cheaper than double); branch-free, so the compiler vectorises it. Float keeps the
  /// disparity to 1e-6 px and the depth to 1 um, far below the 1/32 px and 1 mm steps.
  DVE_VECTOR_CLONES
  void Row(const float* z, const float* unit_noise, const float* static_offset, int n,
           float* out) const {
    constexpr float kMagic = 0x1.8p23f;  // as RoundNearest, for |x| < 2^22
    const auto round = [](float x) { return (x + kMagic) - kMagic; };
    const float fb_f = static_cast<float>(fb), fb_out = static_cast<float>(fb_reported);
    const float sigma_f = static_cast<float>(sigma_d);
    const float step_f = static_cast<float>(step), inv_step_f = static_cast<float>(inv_step);
    const float unit_f = static_cast<float>(unit), inv_unit_f = static_cast<float>(inv_unit);
    if (step > 0.0) {
      for (int i = 0; i < n; ++i) {
        const float raw = fb_f / z[i] + sigma_f * unit_noise[i] + static_offset[i];
        const float disparity = round(raw * inv_step_f) * step_f;
        out[i] = round(fb_out / disparity * inv_unit_f) * unit_f;
      }
    } else {
      for (int i = 0; i < n; ++i) {
        const float disparity = fb_f / z[i] + sigma_f * unit_noise[i] + static_offset[i];
        out[i] = round(fb_out / disparity * inv_unit_f) * unit_f;
      }
    }
  }
};

/// 1-D Gaussian kernel (CV_32F) of standard deviation `sigma_px`, scaled so that smoothing unit
/// white noise with it along rows and columns leaves unit variance: the separable g x g leaves
/// (sum g_i^2)^2, and dividing g by sqrt(sum g_i^2) restores 1.
cv::Mat UnitVarianceKernel(double sigma_px) {
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_px));
  cv::Mat kernel = cv::getGaussianKernel(2 * radius + 1, sigma_px, CV_64F);
  kernel = kernel / std::sqrt(kernel.dot(kernel));
  kernel.convertTo(kernel, CV_32F);
  return kernel;
}

/// Maps 16-bit words to zero-mean, unit-variance uniforms (branch-free, so that it vectorises).
DVE_VECTOR_CLONES void WordsToUnitUniforms(const std::uint16_t* words, std::size_t count,
                                           float* out) {
  constexpr float kHalfWidth = 1.7320508075688772f;  // sqrt(3): variance 1
  constexpr float kScale = 2.0f * kHalfWidth / 65536.0f;
  for (std::size_t i = 0; i < count; ++i) {
    out[i] = (static_cast<float>(words[i]) + 0.5f) * kScale - kHalfWidth;
  }
}

/// Fills `count` 16-bit words from `lanes`, four from each 64-bit output (the low ones first),
/// a block at a time.
void FillWords(std::uint16_t* out, std::size_t count, FourLaneStream& lanes) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
                "a draw's 16-bit words are read from memory, low word first");
  constexpr std::size_t kBlockOutputs = 256;
  std::uint64_t block[kBlockOutputs];
  for (std::size_t done = 0; done < count; done += 4 * kBlockOutputs) {
    const std::size_t words = std::min(4 * kBlockOutputs, count - done);
    FillFromLanes(lanes, block, (words + 3) / 4);
    std::memcpy(out + done, block, words * sizeof out[0]);
  }
}

/// Fills `count` floats with independent zero-mean, unit-variance uniforms, one from each
/// 16-bit word (FillWords), a block of words at a time.
void FillUnitUniforms(float* out, std::size_t count, FourLaneStream& lanes) {
  constexpr std::size_t kBlockWords = 1024;
  std::uint16_t words[kBlockWords];
  for (std::size_t done = 0; done < count; done += kBlockWords) {
    const std::size_t n = std::min(kBlockWords, count - done);
    FillWords(words, n, lanes);
    WordsToUnitUniforms(words, n, out + done);
  }
}

/// One line of a symmetric filter: out[c] = sum over |j| <= radius of taps[|j|] centre[c + j
/// tap_stride], for c < n (taps[0] is the kernel's centre), summed as taps[0] centre[c], then
/// + taps[j] (before + after) for j = 1 .. radius. The loop vectorises across c: tap_stride 1
/// filters along a row, the row stride down the columns.
template <int kRadius>
DVE_VECTOR_CLONES void FilterSymmetricFixed(const float* __restrict centre,
                                            std::ptrdiff_t tap_stride,
                                            const float* __restrict taps, int n,
                                            float* __restrict out) {
  float weights[kRadius + 1];
  for (int j = 0; j <= kRadius; ++j) weights[j] = taps[j];
  for (int c = 0; c < n; ++c) {
    float sum = weights[0] * centre[c];
    for (int j = 1; j <= kRadius; ++j) {
      sum += weights[j] * (centre[c - j * tap_stride] + centre[c + j * tap_stride]);
    }
    out[c] = sum;
  }
}

/// The same for any radius: one pass over the line per pair of taps.
DVE_VECTOR_CLONES
void FilterSymmetricAnyRadius(const float* __restrict centre, std::ptrdiff_t tap_stride,
                              const float* __restrict taps, int radius, int n,
                              float* __restrict out) {
  for (int c = 0; c < n; ++c) out[c] = taps[0] * centre[c];
  for (int j = 1; j <= radius; ++j) {
    const float weight = taps[j];
    const float* before = centre - j * tap_stride;
    const float* after = centre + j * tap_stride;
    for (int c = 0; c < n; ++c) out[c] += weight * (before[c] + after[c]);
  }
}

/// FilterSymmetricFixed for the radii of correlation lengths up to 2 px (the taps then stay
/// in registers), else FilterSymmetricAnyRadius: the same sums either way.
void FilterSymmetric(const float* centre, std::ptrdiff_t tap_stride, const float* taps,
                     int radius, int n, float* out) {
  switch (radius) {
    case 1: return FilterSymmetricFixed<1>(centre, tap_stride, taps, n, out);
    case 2: return FilterSymmetricFixed<2>(centre, tap_stride, taps, n, out);
    case 3: return FilterSymmetricFixed<3>(centre, tap_stride, taps, n, out);
    case 4: return FilterSymmetricFixed<4>(centre, tap_stride, taps, n, out);
    case 5: return FilterSymmetricFixed<5>(centre, tap_stride, taps, n, out);
    case 6: return FilterSymmetricFixed<6>(centre, tap_stride, taps, n, out);
    default: return FilterSymmetricAnyRadius(centre, tap_stride, taps, radius, n, out);
  }
}

/// `white` (CV_32FC1, padded by the kernel's radius on every side) smoothed with the separable
/// symmetric `kernel` down its columns and then along its rows, into `smooth` (the unpadded
/// size): only the part that needs no border, a row at a time. `column_pass`: scratch.
void SmoothSeparable(const cv::Mat& white, const cv::Mat& kernel, cv::Mat& smooth,
                     std::vector<float>& column_pass) {
  const int radius = kernel.rows / 2;
  const int rows = white.rows - 2 * radius, cols = white.cols - 2 * radius;
  smooth.create(rows, cols, CV_32FC1);
  column_pass.resize(white.cols);
  const float* taps = kernel.ptr<float>(radius);
  const auto row_stride = static_cast<std::ptrdiff_t>(white.step1());
  for (int r = 0; r < rows; ++r) {
    FilterSymmetric(white.ptr<float>(r + radius), row_stride, taps, radius, white.cols,
                    column_pass.data());
    FilterSymmetric(column_pass.data() + radius, 1, taps, radius, cols, smooth.ptr<float>(r));
  }
}

/// A unit-variance Gaussian field of `size`, smoothed with `kernel` (white when empty); a view
/// into `white` or `smooth`. Padding by the kernel radius gives border pixels the same
/// statistics as inner ones. A smoothed field is a weighted sum of many white values (the
/// 1.5 px kernel mixes the equivalent of 2 pi 1.5^2 = 14 of them), close to Gaussian whatever
/// their own distribution: its excess kurtosis is the input's (-1.2 for a uniform) divided by
/// that number, -0.09. So it is drawn from uniforms, four to a random word and several times
/// cheaper than normals; a white field needs true normals.
cv::Mat GaussianField(cv::Size size, const cv::Mat& kernel, RandomStream& stream, cv::Mat& white,
                      cv::Mat& smooth) {
  thread_local std::vector<float> column_pass;
  const int pad = kernel.empty() ? 0 : kernel.rows / 2;
  white.create(size.height + 2 * pad, size.width + 2 * pad, CV_32FC1);
  if (kernel.empty()) {
    FillZigguratNormals(white.ptr<float>(0), white.total(), stream);
    return white;
  }
  FourLaneStream lanes(stream.NextU64());
  FillUnitUniforms(white.ptr<float>(0), white.total(), lanes);
  SmoothSeparable(white, kernel, smooth, column_pass);
  return smooth;
}

}  // namespace

D435DepthModel::D435DepthModel(const DepthNoiseConfig& config) : config_(config) {
  config_.Validate();
  if (config_.correlation_length_px > 0.0) kernel_ = UnitVarianceKernel(config_.correlation_length_px);
}

D435DepthModel::D435DepthModel(const DepthNoiseConfig& config, const CameraIntrinsics& color,
                               RandomStream unit_stream)
    : D435DepthModel(config) {
  unit_intrinsics_ = color;
  scale_error_ = config_.scale_error_sigma * unit_stream.Normal();
  // The field lives on the depth imager; seen from the colour camera it is stretched by
  // fx / f (its 15 mm parallax, under 6 px beyond 1 m, is small against the correlation).
  // Drawn on a grid `step` times coarser, where the correlation spans 4 cells, and
  // interpolated bilinearly: that keeps 98.5 % of the variance at a cell's centre, at a small
  // fraction of the cost of the full-size kernel.
  const double correlation_px =
      config_.static_correlation_px * color.fx / config_.stereo_focal_px;
  const int step = std::max(1, static_cast<int>(correlation_px / 4.0));
  const cv::Size coarse((color.width_px + step - 1) / step + 1,
                        (color.height_px + step - 1) / step + 1);
  cv::Mat white, smooth;
  const cv::Mat field = GaussianField(coarse, UnitVarianceKernel(correlation_px / step),
                                      unit_stream, white, smooth);
  cv::Mat fine;
  cv::resize(field, fine, cv::Size(coarse.width * step, coarse.height * step), 0, 0,
             cv::INTER_LINEAR);
  static_disparity_px_ = fine(cv::Rect(0, 0, color.width_px, color.height_px)) *
                         config_.static_disparity_sigma_px;
}

double D435DepthModel::DepthSigma(double z) const { return config_.stereo().DepthSigma(z); }

cv::Mat D435DepthModel::NoiseField(cv::Size size, RandomStream& stream, cv::Mat& white,
                                   cv::Mat& smooth) const {
  return GaussianField(size, kernel_, stream, white, smooth);
}

namespace {

/// Buffers reused from frame to frame (one set per thread): fresh multi-megabyte allocations
/// cost a page fault per 4 KiB, more than the model itself.
struct Scratch {
  cv::Mat white, smooth, fate;
  /// Per column of a row: the nearest and farthest return of its three rows, then of the 3x3
  /// neighbourhood.
  std::vector<float> column_near, column_far, near_row, far_row;
  std::vector<std::uint16_t> words;     ///< a random word per pixel of a row
  std::vector<std::int32_t> artefacts;  ///< ArtefactRow's outcome per pixel of a row
  /// A row's fates while they are decided, in 32 bits: the vector code that decides them then
  /// needs no narrowing to bytes until the row is done.
  std::vector<std::int32_t> fates;
  std::vector<float> covered_from;  ///< OcclusionRow's running minimum
  std::vector<double> xs, ys;
  std::vector<float> xs_f;
  std::vector<float> view_a;  ///< per column: u + 1/2 of the left imager for a point at infinity
  std::vector<float> zero_row;
  std::vector<float> right_x;  ///< per pixel of a row: x / z as the right imager sees it
  std::vector<float> measured_row;
  std::vector<float> grazing_row;
  std::vector<std::uint8_t> flying_row;  ///< 1 for a flying pixel
};

/// For pixel c of a row: the dot product of the surface normal with the pixel's ray, and the
/// product of their squared norms. The normal is the cross product of the chords between the
/// back-projected left/right and up/down neighbours.
struct NormalAndRay {
  float dot = 0.0f;
  float norms_sq = 0.0f;
};
inline NormalAndRay SurfaceNormalAndRay(const float* z_up, const float* z_row,
                                        const float* z_down, const float* xs, float yu, float yc,
                                        float yd, int c) {
  const float zl = z_row[c - 1], zr = z_row[c + 1], zu = z_up[c], zd = z_down[c];
  const float xl = xs[c - 1], xr = xs[c + 1], xc = xs[c];
  const float au_x = xr * zr - xl * zl, au_y = yc * (zr - zl), au_z = zr - zl;
  const float av_x = xc * (zd - zu), av_y = yd * zd - yu * zu, av_z = zd - zu;
  const float n_x = au_y * av_z - au_z * av_y;
  const float n_y = au_z * av_x - au_x * av_z;
  const float n_z = au_x * av_y - au_y * av_x;
  return {n_x * xc + n_y * yc + n_z,
          (n_x * n_x + n_y * n_y + n_z * n_z) * (xc * xc + yc * yc + 1.0f)};
}

/// Step 2 for the inner pixels 1 .. n-2 of one row, branch-free so that it vectorises:
/// out[c] = (cos(angle) / cos(start))^2 for the angle between normal and ray, computed as
/// (n . ray)^2 / (cos^2 start |n|^2 |ray|^2) so that no square root is needed. Below 1 the
/// angle exceeds the start angle, and the pixel is a hole when 1 - u exceeds its square root
/// (u the pixel's uniform). In float, four or eight pixels an instruction: its 1e-7 relative
/// error moves the start angle by less than 1e-5 deg. A degenerate normal gives NaN (never
/// below 1). Pixels with a neighbour that has no return get a meaningless value; the caller
/// checks them.
DVE_VECTOR_CLONES
void GrazingRow(const float* z_up, const float* z_row, const float* z_down, const float* xs,
                float yu, float yc, float yd, float cos_start_sq, int n, float* out) {
  for (int c = 1; c + 1 < n; ++c) {
    const NormalAndRay nr = SurfaceNormalAndRay(z_up, z_row, z_down, xs, yu, yc, yd, c);
    out[c] = nr.dot * nr.dot / (cos_start_sq * nr.norms_sq);
  }
}

/// GrazingRow's value for pixels that are never grazing (the border, rows without neighbours).
constexpr float kNotGrazing = std::numeric_limits<float>::infinity();

/// The nearest and farthest return in each pixel's 3x3 neighbourhood within the image, for one
/// row (`z_up`, `z_down`: the rows above and below, the row itself at the image's border).
/// Pixels with no return are left out: infinitely far for the nearest (the largest float), 0
/// for the farthest. `column_near`, `column_far`: scratch of n floats each.
DVE_VECTOR_CLONES
void NeighbourhoodRangeRow(const float* z_up, const float* z_row, const float* z_down, int n,
                           float* column_near, float* column_far, float* near, float* far) {
  constexpr float kNoReturn = std::numeric_limits<float>::max();
  const auto or_far = [](float z) { return z > 0.0f ? z : kNoReturn; };
  for (int c = 0; c < n; ++c) {
    column_far[c] = std::max(std::max(z_up[c], z_row[c]), z_down[c]);
    column_near[c] = std::min(std::min(or_far(z_up[c]), or_far(z_row[c])), or_far(z_down[c]));
  }
  for (int c = 1; c + 1 < n; ++c) {
    far[c] = std::max(std::max(column_far[c - 1], column_far[c]), column_far[c + 1]);
    near[c] = std::min(std::min(column_near[c - 1], column_near[c]), column_near[c + 1]);
  }
  const int last = n - 1, before_last = std::max(n - 2, 0), second = std::min(1, last);
  far[0] = std::max(column_far[0], column_far[second]);
  near[0] = std::min(column_near[0], column_near[second]);
  far[last] = std::max(column_far[before_last], column_far[last]);
  near[last] = std::min(column_near[before_last], column_near[last]);
}

/// The first index >= c below n whose flag is set, else n. Skips eight clear flags at a time:
/// few pixels are flagged, and a branch per pixel would cost more than the passes that flag.
inline int NextFlagged(const std::uint8_t* flags, int c, int n) {
  for (; c + 8 <= n; c += 8) {
    std::uint64_t word;
    std::memcpy(&word, flags + c, sizeof word);
    if (word != 0) break;
  }
  while (c < n && flags[c] == 0) ++c;
  return c;
}

/// What decides the fate of a pixel without artefacts (steps 3 to 5), as floats. With
/// a = u_L + 1/2 of the left imager for a point at infinity (per column of the colour image),
/// the point at depth z has u_L + 1/2 = a + f c / z (c = color_offset_m) and is seen by the
/// right imager at u_R + 1/2 = a + f (c - B) / z; an image spans [-1/2, width - 1/2].
struct Validity {
  bool left_band;
  bool row_outside;  ///< the whole row is above or below the left imager's view
  float fc;          ///< f c [px m]
  float f_band;      ///< f (B - c) [px m]: the left band is a z < f (B - c)
  float width;       ///< the left imager's width [px]
  float min_range, max_range;
};

/// Fate and output of every pixel of a row as if it had no artefact, branch-free so that it
/// vectorises (ArtefactRow then applies the artefacts).
DVE_VECTOR_CLONES
void ValidRow(const Validity& v, const float* view_a, const float* z, const float* measured,
              int n, float* out, std::int32_t* fate) {
  // Written with all-ones/all-zeros integer masks instead of conditions: GCC vectorises
  // that, not a chain of ?: (control flow).
  constexpr std::int32_t kNone = int(DepthPixelFate::kNoReturn);
  constexpr std::int32_t kOut = int(DepthPixelFate::kOutOfRange);
  constexpr std::int32_t kBand = int(DepthPixelFate::kLeftBand);
  constexpr std::int32_t kUnseen = int(DepthPixelFate::kOutsideDepthView);
  static_assert(int(DepthPixelFate::kValid) == 0, "a valid pixel has no fate bits");
  const auto mask = [](bool b) { return -static_cast<std::int32_t>(b); };
  // The limits in locals: the stores below could alias `v`, which would force reloads.
  const std::int32_t band_on = mask(v.left_band);
  const std::int32_t row_outside = mask(v.row_outside);
  const float fc = v.fc, f_band = v.f_band, width = v.width;
  const float min_range = v.min_range, max_range = v.max_range;
  for (int c = 0; c < n; ++c) {
    const float zc = z[c], mc = measured[c], az = view_a[c] * zc;
    const std::int32_t hit = mask(zc > 0.0f);
    // Outside the left imager (u_L + 1/2 < 0 or > width, times z), else in its left band.
    const std::int32_t unseen =
        band_on & (row_outside | mask(az + fc < 0.0f) | mask(az + fc > width * zc));
    const std::int32_t band = band_on & ~unseen & mask(az < f_band);
    const std::int32_t in_range = mask((mc >= min_range) & (mc <= max_range));
    // No return, else unseen, else the band, else out of range, else valid.
    fate[c] = (~hit & kNone) | (hit & unseen & kUnseen) | (hit & band & kBand) |
              (hit & ~unseen & ~band & ~in_range & kOut);
    std::int32_t out_bits;  // the measured depth where valid, else +0.0f (all bits zero)
    std::memcpy(&out_bits, &mc, sizeof out_bits);
    out_bits &= hit & ~unseen & ~band & in_range;
    std::memcpy(&out[c], &out_bits, sizeof out_bits);
  }
}

/// A row's fates as the bytes of the fate image.
DVE_VECTOR_CLONES
void NarrowFates(const std::int32_t* fates, int n, std::uint8_t* out) {
  for (int c = 0; c < n; ++c) out[c] = static_cast<std::uint8_t>(fates[c]);
}

/// Whether ValidRow found the pixel unseen by the depth imagers (left band, outside the left
/// imager's view): an artefact then leaves its fate and its depth 0 as they are.
inline bool Unseen(std::int32_t fate) {
  return (fate == std::int32_t(DepthPixelFate::kLeftBand)) |
         (fate == std::int32_t(DepthPixelFate::kOutsideDepthView));
}

/// What steps 1 and 2 do to one pixel.
enum Artefact : std::int32_t { kNoArtefact = 0, kDropout = 1, kHole = 2, kFlying = 3 };

/// The inputs of ArtefactRow.
struct ArtefactInputs {
  const float* z_up;
  const float* z;
  const float* z_down;
  const float* near;     ///< nearest return of each 3x3 neighbourhood
  const float* far;      ///< farthest
  const float* grazing;  ///< GrazingRow's (cos(angle) / cos(start))^2
  const std::uint16_t* words;  ///< a random word per pixel: its uniform (w + 1/2) / 2^16
  float jump, p_drop, p_fly;
};

/// Steps 1 and 2 for every pixel of a row, branch-free so that it vectorises: a pixel with a
/// return on a discontinuity (its 3x3 neighbourhood spans more than `jump` of its nearest
/// depth) drops out when u < p_drop and flies when u < p_drop + p_fly; one beyond the grazing
/// start angle, all four neighbours with a return, is a hole when u < 1 - cos(angle) /
/// cos(start). Border pixels are never grazing (no normal), and their neighbours are not read.
DVE_VECTOR_CLONES
void ArtefactRow(const ArtefactInputs& in, int n, std::int32_t* artefact) {
  const float jump = in.jump, p_drop = in.p_drop, p_fly = in.p_fly;
  const auto decide = [&](int c, bool may_graze) {
    const float u = (static_cast<float>(in.words[c]) + 0.5f) * 0x1.0p-16f, keep = 1.0f - u;
    const bool hit = in.z[c] > 0.0f;
    const bool edge = hit & (in.far[c] - in.near[c] > jump * in.near[c]);
    const bool dropout = edge & (u < p_drop);
    const bool flying = edge & !dropout & (u < p_drop + p_fly);
    const bool hole = may_graze & hit & !edge & (in.grazing[c] < keep * keep);
    return static_cast<std::int32_t>(dropout * kDropout + hole * kHole + flying * kFlying);
  };
  for (int c = 1; c + 1 < n; ++c) {
    const bool neighbours = (in.z[c - 1] > 0.0f) & (in.z[c + 1] > 0.0f) & (in.z_up[c] > 0.0f) &
                            (in.z_down[c] > 0.0f);
    artefact[c] = decide(c, neighbours);
  }
  artefact[0] = decide(0, false);
  if (n > 1) artefact[n - 1] = decide(n - 1, false);
}

/// Applies ArtefactRow's dropouts and holes to a row's fates and depths (left-band and
/// outside-view fates stand: those pixels have depth 0 already), branch-free, and flags the
/// flying pixels for the caller.
DVE_VECTOR_CLONES
void ApplyDropoutsAndHoles(const std::int32_t* artefact, int n, float* out, std::int32_t* fate,
                           std::uint8_t* flying) {
  const auto removed = [artefact](int c) {
    return (artefact[c] == kDropout) | (artefact[c] == kHole);
  };
  for (int c = 0; c < n; ++c) out[c] = removed(c) ? 0.0f : out[c];
  for (int c = 0; c < n; ++c) {
    const std::int32_t prior = fate[c];
    const std::int32_t removed_as = artefact[c] == kDropout
                                        ? std::int32_t(DepthPixelFate::kEdgeDropout)
                                        : std::int32_t(DepthPixelFate::kGrazingHole);
    fate[c] = (removed(c) & !Unseen(prior)) ? removed_as : prior;
    flying[c] = static_cast<std::uint8_t>(artefact[c] == kFlying);
  }
}

/// Step 4's occlusion test for one row: a pixel is hidden from the right imager when a pixel
/// to its right (a nearer surface) covers it in the right image. `xs` are the normalised x of
/// the colour columns, `shift` = c - B [m]; the right image's normalised x of a point is
/// x / z + shift / z. Scanning from the right, the smallest such x so far is the centre of the
/// leftmost covering pixel, whose footprint reaches half a pixel further. A pixel is hidden when
/// its centre lies more than a quarter pixel inside that footprint, i.e. right of
/// covered_from - `reach` (normalised, a quarter pixel): with that margin, neighbours on one
/// plane, a pixel apart, never cover each other unless the right imager sees the plane beyond
/// 75 deg from its ray, where grazing holes take most of it.
/// `right_x`, `covered_from`: scratch of n floats each. Sets fate and output of the hidden
/// pixels with a return. The left imager's own occlusion (the registration hole) lies inside
/// this shadow: its shift c is smaller than c - B in magnitude, in the same direction.
DVE_VECTOR_CLONES
void OcclusionRow(const float* z, const float* xs, float shift, float reach, int n,
                  float* right_x, float* covered_from, float* out, std::int32_t* fate) {
  constexpr float kNever = std::numeric_limits<float>::infinity();
  for (int c = 0; c < n; ++c) {
    // No return: +infinity, so that it never covers anything. The division is done for every
    // pixel and its result selected, so that the loop vectorises.
    const float seen_at = xs[c] + shift / z[c];
    right_x[c] = z[c] > 0.0f ? seen_at : kNever;
  }
  SmallestToTheRight(right_x, n, covered_from);
  // Hidden pixels get depth 0 and their fate, selected without branches (two loops: GCC 12
  // vectorises neither with both stores in one).
  const auto hidden = [&](int c) {
    return (right_x[c] > covered_from[c] - reach) & (right_x[c] != kNever);
  };
  for (int c = 0; c < n; ++c) out[c] = hidden(c) ? 0.0f : out[c];
  for (int c = 0; c < n; ++c) {
    fate[c] = hidden(c) ? std::int32_t(DepthPixelFate::kOcclusionShadow) : fate[c];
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
  if (!static_disparity_px_.empty() &&
      (k.width_px != unit_intrinsics_.width_px || k.height_px != unit_intrinsics_.height_px ||
       k.fx != unit_intrinsics_.fx || k.fy != unit_intrinsics_.fy ||
       k.cx != unit_intrinsics_.cx || k.cy != unit_intrinsics_.cy)) {
    throw std::invalid_argument(
        "D435DepthModel::Apply: the unit's static errors were drawn for other intrinsics");
  }
  if (k.width_px != cols || k.height_px != rows) {
    throw std::invalid_argument("D435DepthModel::Apply: the intrinsics are for " +
                                std::to_string(k.width_px) + "x" + std::to_string(k.height_px) +
                                ", the depth image is " + std::to_string(cols) + "x" +
                                std::to_string(rows));
  }
  thread_local Scratch scratch;
  const cv::Mat noise = NoiseField(true_depth.size(), stream, scratch.white, scratch.smooth);
  FourLaneStream artefact_lanes(stream.NextU64());  // steps 1 and 2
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
  // The left imager's u + 1/2 for a point at infinity on each colour column (principal point
  // centred).
  const double f_depth = config_.stereo_focal_px;
  const double depth_cx = 0.5 * (config_.depth_width_px - 1);
  const double depth_cy = 0.5 * (config_.depth_height_px - 1);
  scratch.view_a.resize(cols);
  for (int c = 0; c < cols; ++c) scratch.view_a[c] = static_cast<float>(f_depth * xs[c] + depth_cx + 0.5);
  scratch.zero_row.assign(cols, 0.0f);
  scratch.right_x.resize(cols);
  scratch.covered_from.resize(cols);
  for (std::vector<float>* row :
       {&scratch.column_near, &scratch.column_far, &scratch.near_row, &scratch.far_row}) {
    row->resize(cols);
  }
  scratch.words.resize(cols);
  scratch.artefacts.resize(cols);
  scratch.fates.resize(cols);
  std::int32_t* const fates = scratch.fates.data();

  // Configuration in locals: the compiler cannot keep members in registers across the byte
  // stores below.
  const double fb = f_depth * config_.baseline_m;
  const double step = config_.disparity_step_px;
  const Measurement measure{fb,
                            (1.0 + scale_error_) * fb,
                            config_.subpixel_sigma_px,
                            step,
                            step > 0.0 ? 1.0 / step : 0.0,
                            config_.depth_unit_m,
                            1.0 / config_.depth_unit_m};
  const bool left_band = config_.left_band;
  const double min_range = config_.min_range_m;
  const double max_range = config_.max_range_m;
  const double start_rad = config_.grazing_hole_start_deg * kDegToRad;
  const double cos_start = std::cos(start_rad);
  const double cos_start_sq = cos_start * cos_start;
  const double p_drop = config_.edge_dropout_probability;
  const double p_fly = config_.flying_pixel_probability;
  const double jump = config_.edge_jump_fraction;
  scratch.measured_row.resize(cols);
  float* const measured_row = scratch.measured_row.data();
  scratch.grazing_row.resize(cols);
  float* const grazing_row = scratch.grazing_row.data();

  scratch.flying_row.resize(cols);
  std::uint8_t* const flying_row = scratch.flying_row.data();
  std::uint16_t* const words = scratch.words.data();
  std::int32_t* const artefacts = scratch.artefacts.data();
  const double c_off = config_.color_offset_m;
  Validity validity{left_band,
                    false,
                    static_cast<float>(f_depth * c_off),
                    static_cast<float>(f_depth * (config_.baseline_m - c_off)),
                    static_cast<float>(config_.depth_width_px),
                    static_cast<float>(min_range),
                    static_cast<float>(max_range)};
  const bool occlusion = config_.occlusion_shadow;
  const float shift = static_cast<float>(c_off - config_.baseline_m);
  // Half a pixel of footprint less a quarter pixel of margin (OcclusionRow).
  const float occlusion_reach = static_cast<float>(0.25 / k.fx);

  for (int r = 0; r < rows; ++r) {
    const float* z_row = true_depth.ptr<float>(r);
    const float* z_up = true_depth.ptr<float>(std::max(r - 1, 0));
    const float* z_down = true_depth.ptr<float>(std::min(r + 1, rows - 1));
    float* const near_row = scratch.near_row.data();
    float* const far_row = scratch.far_row.data();
    NeighbourhoodRangeRow(z_up, z_row, z_down, cols, scratch.column_near.data(),
                          scratch.column_far.data(), near_row, far_row);
    const float* n_row = noise.ptr<float>(r);
    float* o_row = out.ptr<float>(r);
    std::uint8_t* f_row = fate.ptr<std::uint8_t>(r);
    const bool inner_row = r > 0 && r + 1 < rows;
    const double yc = ys[r];
    const double yu = ys[std::max(r - 1, 0)], yd = ys[std::min(r + 1, rows - 1)];
    const double v_depth = f_depth * yc + depth_cy;  // the row in the left imager
    validity.row_outside = v_depth < -0.5 || v_depth > config_.depth_height_px - 0.5;
    const float* s_row =
        static_disparity_px_.empty() ? scratch.zero_row.data() : static_disparity_px_.ptr<float>(r);
    measure.Row(z_row, n_row, s_row, cols, measured_row);
    // Border pixels have no normal: never grazing.
    if (inner_row) {
      GrazingRow(z_up, z_row, z_down, scratch.xs_f.data(), static_cast<float>(yu),
                 static_cast<float>(yc), static_cast<float>(yd),
                 static_cast<float>(cos_start_sq), cols, grazing_row);
      grazing_row[0] = grazing_row[cols - 1] = kNotGrazing;
    } else {
      std::fill(grazing_row, grazing_row + cols, kNotGrazing);
    }
    ValidRow(validity, scratch.view_a.data(), z_row, measured_row, cols, o_row, fates);
    // 1. and 2.: a random word for every pixel, whether or not it has an artefact.
    FillWords(words, cols, artefact_lanes);
    const ArtefactInputs artefact_inputs{z_up,        z_row, z_down,     near_row,
                                         far_row,     grazing_row,   words,
                                         float(jump), float(p_drop), float(p_fly)};
    ArtefactRow(artefact_inputs, cols, artefacts);
    ApplyDropoutsAndHoles(artefacts, cols, o_row, fates, flying_row);
    // The flying pixels: a depth between the nearest and the farthest, measured again (steps
    // 3 and 5) and checked against the range (4).
    for (int c = NextFlagged(flying_row, 0, cols); c < cols;
         c = NextFlagged(flying_row, c + 1, cols)) {
      const double u = (words[c] + 0.5) * 0x1.0p-16;
      const double z_near = near_row[c], z_far = far_row[c];
      const double z_measured =
          measure(z_near + (u - p_drop) / p_fly * (z_far - z_near), n_row[c], s_row[c]);
      DepthPixelFate outcome = DepthPixelFate::kFlyingPixel;
      if (Unseen(fates[c])) {
        outcome = static_cast<DepthPixelFate>(fates[c]);
      } else if (!(z_measured >= min_range && z_measured <= max_range)) {
        outcome = DepthPixelFate::kOutOfRange;
      }
      fates[c] = std::int32_t(outcome);
      o_row[c] = outcome == DepthPixelFate::kFlyingPixel ? static_cast<float>(z_measured) : 0.0f;
    }
    if (occlusion) {
      OcclusionRow(z_row, scratch.xs_f.data(), shift, occlusion_reach, cols,
                   scratch.right_x.data(), scratch.covered_from.data(), o_row, fates);
    }
    NarrowFates(fates, cols, f_row);
  }
}

}  // namespace dve
