#include "sim/sensors/motion_blur.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "estimator/core/vector_clones.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dve {

namespace {

// Three channels (B, G, R) and an unused fourth in one SSE register: a pixel's whole colour
// is one instruction (GCC/Clang vector extensions, SSE2 on x86-64).
using Lanes = std::int32_t __attribute__((vector_size(16)));
using LanesF = float __attribute__((vector_size(16)));

// Depths under this count as it [m]: keeps 1 / z and the paths finite (the renderer's near
// plane is farther).
constexpr float kMinDepth = 1e-3f;
// Paths are cut to this extent [px], so that positions convert to int safely.
constexpr float kMaxPathPx = 1e6f;
inline float Cut(float px) { return std::min(std::max(px, -kMaxPathPx), kMaxPathPx); }
// Paths at least this long along their major axis [px] are integrated exactly from the line
// sums; shorter ones are sampled once per line they cross, where the sums' float fractions
// would lose precision in the division by the length.
constexpr float kExactLengthPx = 0.5f;

/// Running sums of the render along its rows or its columns (lines): knot i of a line holds
/// the sum of its pixels 0 .. i-1 (whole numbers, exact in float: below 2^24 on lines up to
/// 65,000 pixels), so a line's integral between any two positions is a difference of two knots
/// plus the fractions of the end pixels. The axis is part of the type, so that the strides of
/// the row sums' knots are known where they are read.
template <bool kAlongRows>
struct LineSums {
  const LanesF* knots = nullptr;
  int length = 0;  ///< pixels per line
  int last_line = 0;

  /// Row sums: a row's length + 1 knots side by side, one row after the other. Column sums:
  /// knot i of every column side by side (BuildColumnSums).
  const LanesF* Line(int k) const { return knots + k * (kAlongRows ? length + 1 : 1); }
  LanesF Knot(const LanesF* line, int i) const {
    return line[i * (kAlongRows ? 1 : last_line + 1)];
  }
  LanesF Pixel(const LanesF* line, int i) const { return Knot(line, i + 1) - Knot(line, i); }
};
using RowSums = LineSums<true>;
using ColumnSums = LineSums<false>;

inline Lanes PixelLanes(const std::uint8_t* p) { return Lanes{p[0], p[1], p[2], 0}; }
// The sums run in integers (one cycle an add, where a float add takes three) and are stored
// as floats.
inline LanesF AsFloat(Lanes sum) { return __builtin_convertvector(sum, LanesF); }

/// PixelLanes for a pixel that is not the last of its row: one 4-byte load, the next pixel's
/// first byte masked away.
inline Lanes InnerPixelLanes(const std::uint8_t* p) {
#if defined(__SSE2__)
  std::int32_t word;
  std::memcpy(&word, p, 4);
  const __m128i zero = _mm_setzero_si128();
  const __m128i bytes = _mm_cvtsi32_si128(word & 0xFFFFFF);
  return Lanes(_mm_unpacklo_epi16(_mm_unpacklo_epi8(bytes, zero), zero));
#else
  return PixelLanes(p);
#endif
}

/// Fills `knots` with the sums along the rows of `bgr` ((cols + 1) knots per row).
RowSums BuildRowSums(const cv::Mat& bgr, std::vector<LanesF>& knots) {
  const int rows = bgr.rows, cols = bgr.cols;
  knots.resize(static_cast<std::size_t>(rows) * (cols + 1));
  LanesF* knot = knots.data();
  for (int r = 0; r < rows; ++r) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(r);
    Lanes sum{};
    *knot++ = AsFloat(sum);
    for (int c = 0; c + 1 < cols; ++c, p += 3) *knot++ = AsFloat(sum += InnerPixelLanes(p));
    *knot++ = AsFloat(sum += PixelLanes(p));
  }
  return {knots.data(), cols, rows - 1};
}

/// Fills `knots` with the sums down the columns of `bgr`, stored row by row (knot r of
/// column c at r cols + c), so that they are built in one pass over the image.
ColumnSums BuildColumnSums(const cv::Mat& bgr, std::vector<LanesF>& knots) {
  const int rows = bgr.rows, cols = bgr.cols;
  // Every knot but the first line's is written below: nothing else to zero.
  knots.resize(static_cast<std::size_t>(rows + 1) * cols);
  std::fill(knots.begin(), knots.begin() + cols, LanesF{});
  for (int r = 0; r < rows; ++r) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(r);
    const LanesF* above = knots.data() + static_cast<std::size_t>(r) * cols;
    LanesF* below = knots.data() + static_cast<std::size_t>(r + 1) * cols;
    for (int c = 0; c < cols; ++c, p += 3) below[c] = above[c] + AsFloat(PixelLanes(p));
  }
  return {knots.data(), rows, cols - 1};
}

/// Where position s [px] falls on a line: pixel i (clamped to the image: beyond it, the
/// border pixel continues) and the fraction f = s + 1/2 - i, which may leave [0, 1) beyond the
/// border.
struct LinePosition {
  int i;
  float f;
};
inline LinePosition At(float s, int length) {
  const float x = s + 0.5f;  // pixel i covers x in [i, i + 1)
  // Truncation differs from floor only on (-1, 0), which the clamp sends to 0 either way.
  const int i = std::clamp(static_cast<int>(x), 0, length - 1);
  return {i, x - static_cast<float>(i)};
}

/// The line nearest position t [px] across the lines, clamped like the pixels.
inline int LineOf(float t, int last_line) {
  return std::clamp(static_cast<int>(t + 0.5f), 0, last_line);
}

/// Where a path starting at (s0, t0) [px], moving `along_per_across` along per pixel across,
/// crosses line k + 1/2 (At on a line of `length` pixels).
inline LinePosition CrossingOf(float s0, float t0, float along_per_across, int k, int length) {
  return At(s0 + (k + 0.5f - t0) * along_per_across, length);
}

/// The integral of the render along a path, as an exact integer part (whole pixels) and the
/// float fractions of the end pixels of each run.
struct PathIntegral {
  LanesF whole{};
  LanesF part{};

  /// `line`'s integral from a to b (negative when b lies before a): with P(s) = knot[i] +
  /// f pixel[i] the integral from the image's edge, P(b) - P(a), as its whole pixels and its
  /// end pixels' fractions.
  template <class Sums>
  static LanesF Whole(const Sums& sums, const LanesF* line, LinePosition a, LinePosition b) {
    return sums.Knot(line, b.i) - sums.Knot(line, a.i);
  }
  template <class Sums>
  static LanesF Part(const Sums& sums, const LanesF* line, LinePosition a, LinePosition b) {
    return b.f * sums.Pixel(line, b.i) - a.f * sums.Pixel(line, a.i);
  }
  /// A path of one run: its integral without the sums' zero starts (a float + 0 is not free).
  template <class Sums>
  static LanesF OneRun(const Sums& sums, const LanesF* line, LinePosition a, LinePosition b) {
    return Whole(sums, line, a, b) + Part(sums, line, a, b);
  }

  template <class Sums>
  void AddRun(const Sums& sums, const LanesF* line, LinePosition a, LinePosition b) {
    whole += Whole(sums, line, a, b);
    part += Part(sums, line, a, b);
  }
  LanesF Sum() const { return whole + part; }
};

/// One row's paths, column by column (arrays, so that the loop filling them vectorises). A
/// path runs along its major axis (rows when it moves more in u, else columns) and across the
/// lines of that axis: pixel c's starts at (along[c], across[c]) [px] and moves by
/// (d_along[c], d_across[c]) over the exposure, oriented so that d_across >= 0 (the mean along a
/// path does not depend on its direction).
struct RowPaths {
  const float* along;
  const float* across;
  const float* d_along;
  const float* d_across;
  const float* inv_d_along;       ///< 1 / d_along, 0 when |d_along| < kExactLengthPx (narrow)
  const float* vertical;          ///< 1 where the major axis is the columns, else 0
};

/// In a row whose paths all run along the rows: the paths that are wide and stay on one line
/// (most of them), with their two ends as MeanAlongPath finds them (At) and the ends' pixels as
/// indices into the row sums' knots, computed for the whole row at once so that it vectorises.
/// single[c] = 0 for the other paths.
struct SingleRuns {
  const std::int32_t* single;
  const std::int32_t* start_knot;
  const float* start_f;
  const std::int32_t* end_knot;
  const float* end_f;
};

/// FillSingleRuns' loop over RowPaths' arrays (pointers that alias nothing, so that it
/// vectorises).
DVE_VECTOR_CLONES
void FillSingleRunsLoop(const float* __restrict along, const float* __restrict across,
                        const float* __restrict d_along, const float* __restrict d_across,
                        const float* __restrict inv_d_along, int cols, int rows,
                        std::int32_t* __restrict single, std::int32_t* __restrict start_knot,
                        float* __restrict start_f, std::int32_t* __restrict end_knot,
                        float* __restrict end_f) {
  for (int c = 0; c < cols; ++c) {
    const int first = LineOf(across[c], rows - 1);
    const int last = LineOf(across[c] + d_across[c], rows - 1);
    single[c] = (first == last) & (inv_d_along[c] != 0.0f);
    const int line_knot = first * (cols + 1);  // BuildRowSums' layout
    const LinePosition start = At(along[c], cols), end = At(along[c] + d_along[c], cols);
    start_knot[c] = line_knot + start.i, start_f[c] = start.f;
    end_knot[c] = line_knot + end.i, end_f[c] = end.f;
  }
}

/// SingleRuns of one row's `paths` (all along the rows) in an image of `cols` x `rows`; `ints`
/// holds 3 cols values, `floats` 2 cols.
SingleRuns FillSingleRuns(const RowPaths& paths, int cols, int rows, std::int32_t* ints,
                          float* floats) {
  const SingleRuns runs{ints, ints + cols, floats, ints + 2 * cols, floats + cols};
  FillSingleRunsLoop(paths.along, paths.across, paths.d_along, paths.d_across, paths.inv_d_along,
                     cols, rows, ints, ints + cols, floats, ints + 2 * cols, floats + cols);
  return runs;
}

/// Where the paths of one row cross the lines of their major axis, found for the whole row at
/// once, so that it vectorises: crossing j of path c (the point where it crosses line
/// first + j + 1/2, as MeanAlongPath's At finds it) is at [j cols + c], for j < listed. A row
/// that goes path by path crosses lines by the handful, and finding a crossing costs more
/// than integrating its run.
struct Crossings {
  static constexpr int kMaxListed = 8;
  const std::int32_t* i = nullptr;
  const float* f = nullptr;
  int cols = 0;
  int listed = 0;  ///< 0: none are listed (MeanAlongPath finds them itself)
  LinePosition At(int j, int c) const { return {i[j * cols + c], f[j * cols + c]}; }
};

/// A path's lines (MeanAlongPath's first and last) and the sums' length along them, for a
/// path starting `t0` across and moving `dt` across, down the columns if `down`.
struct PathLines {
  int first, last, length;
};
inline PathLines LinesOf(float t0, float dt, bool down, int cols, int rows) {
  const int last_line = down ? cols - 1 : rows - 1;
  return {LineOf(t0, last_line), LineOf(t0 + dt, last_line), down ? rows : cols};
}

/// The most lines any path of the row crosses (RowPaths' arrays as pointers that alias
/// nothing, so that the loop vectorises).
DVE_VECTOR_CLONES
int MostCrossingsLoop(const float* __restrict across, const float* __restrict d_across,
                      const float* __restrict vertical, int cols, int rows) {
  int most = 0;
  for (int c = 0; c < cols; ++c) {
    const PathLines lines = LinesOf(across[c], d_across[c], vertical[c] != 0.0f, cols, rows);
    most = std::max(most, lines.last - lines.first);
  }
  return most;
}

/// Crossing j of every path of the row (paths that cross fewer lines get a position that is
/// never read).
DVE_VECTOR_CLONES
void FillCrossingLoop(const float* __restrict along, const float* __restrict across,
                      const float* __restrict d_along, const float* __restrict d_across,
                      const float* __restrict vertical, int cols, int rows, int j,
                      std::int32_t* __restrict i, float* __restrict f) {
  for (int c = 0; c < cols; ++c) {
    const float t0 = across[c], dt = d_across[c];
    const PathLines lines = LinesOf(t0, dt, vertical[c] != 0.0f, cols, rows);
    const float along_per_across = lines.first < lines.last ? d_along[c] / dt : 0.0f;
    const LinePosition end =
        CrossingOf(along[c], t0, along_per_across, lines.first + j, lines.length);
    i[c] = end.i, f[c] = end.f;
  }
}

/// The Crossings of one row's `paths` in an image of `cols` x `rows`; `ints` and `floats` hold
/// Crossings::kMaxListed cols values each.
Crossings FillCrossings(const RowPaths& paths, int cols, int rows, std::int32_t* ints,
                        float* floats) {
  const int listed = std::min(
      Crossings::kMaxListed,
      MostCrossingsLoop(paths.across, paths.d_across, paths.vertical, cols, rows));
  for (int j = 0; j < listed; ++j) {
    FillCrossingLoop(paths.along, paths.across, paths.d_along, paths.d_across, paths.vertical,
                     cols, rows, j, ints + j * cols, floats + j * cols);
  }
  return {ints, floats, cols, listed};
}

/// The mean of the render (taken as constant over each pixel, borders extended) along path c,
/// uniform in time, from the sums along its major axis. The lines it crosses split it into
/// runs; a wide path's mean is the sum of the runs' exact integrals over d_along, a narrow
/// one's the runs' middle pixels weighted by their share of the path. `crossings`: the wide
/// paths' first crossings, when they were found beforehand.
template <class Sums>
[[gnu::always_inline]] inline LanesF MeanAlongPath(const Sums& sums, const RowPaths& paths,
                                                  const Crossings& crossings, int c) {
  const float s0 = paths.along[c], t0 = paths.across[c];
  const float ds = paths.d_along[c], dt = paths.d_across[c];
  const int first = LineOf(t0, sums.last_line), last = LineOf(t0 + dt, sums.last_line);
  if (paths.inv_d_along[c] != 0.0f) {
    PathIntegral integral;
    // A run ends where the next begins: each crossing's position on a line is found once.
    LinePosition start = At(s0, sums.length);
    // Only paths that cross a line divide: dt > 0 here.
    const float along_per_across = first < last ? ds / dt : 0.0f;
    for (int k = first; k < last; ++k) {  // the run on line k ends where it crosses k + 1/2
      const LinePosition end = k - first < crossings.listed
                                   ? crossings.At(k - first, c)
                                   : CrossingOf(s0, t0, along_per_across, k, sums.length);
      integral.AddRun(sums, sums.Line(k), start, end);
      start = end;
    }
    integral.AddRun(sums, sums.Line(last), start, At(s0 + ds, sums.length));
    return integral.Sum() * paths.inv_d_along[c];
  }
  const auto middle_pixel = [&sums, s0, ds](int k, float share0, float share1) {
    const LanesF* line = sums.Line(k);
    return sums.Pixel(line, At(s0 + 0.5f * (share0 + share1) * ds, sums.length).i);
  };
  if (first == last) return middle_pixel(first, 0.0f, 1.0f);
  LanesF mean{};
  float share = 0.0f;  // the path's parameter, 0 .. 1
  for (int k = first; k < last; ++k) {
    const float share_next = (k + 0.5f - t0) / dt;
    mean += (share_next - share) * middle_pixel(k, share, share_next);
    share = share_next;
  }
  return mean + (1.0f - share) * middle_pixel(last, share, 1.0f);
}

/// MeanAlongPath as a call, for the loop where it is the rare case: inlined there as well, it
/// would crowd the common case's registers.
[[gnu::noinline]] LanesF MeanAlongPathCall(const RowSums& sums, const RowPaths& paths, int c) {
  return MeanAlongPath(sums, paths, Crossings{}, c);
}

/// How many of a row's paths run along the columns, and how many cross a line.
struct PathCounts {
  int vertical = 0;
  int crossing = 0;
};

/// The motion field of one frame (ImageVelocity in single precision, unrolled so that it
/// vectorises: float keeps the positions to 1e-4 px).
class ImageMotion {
 public:
  ImageMotion(const CameraIntrinsics& k, const CameraTwist& twist, double exposure_s)
      : fx_(static_cast<float>(k.fx)),
        fy_(static_cast<float>(k.fy)),
        v_(twist.v_WC_C.cast<float>()),
        w_(twist.w_WC_C.cast<float>()),
        exposure_(static_cast<float>(exposure_s)) {}

  /// The paths of row r (normalised y `y`, true depths `z_row`, normalised x of the columns
  /// `xs`), which start `lead` seconds before the frame's time [s]; `buffer` holds 6 cols
  /// floats. `counts` receives how many paths run along the columns and how many cross lines.
  RowPaths FillRow(const float* xs, float y, const float* z_row, int r, float lead, int cols,
                   float* buffer, PathCounts& counts) const {
    float* const along = buffer;
    float* const across = along + cols;
    float* const d_along = across + cols;
    float* const d_across = d_along + cols;
    float* const inv_d_along = d_across + cols;
    float* const vertical = inv_d_along + cols;
    counts = FillPaths(xs, y, z_row, r, lead, cols, along, across, d_along, d_across,
                       inv_d_along, vertical);
    return {along, across, d_along, d_across, inv_d_along, vertical};
  }

 private:
  /// FillRow's loop: branch-free (every division is done, unwanted results are selected
  /// away) and with pointers that alias nothing else, so that it vectorises.
  DVE_VECTOR_CLONES
  PathCounts FillPaths(const float* __restrict xs, float y, const float* __restrict z_row,
                       int r, float lead, int cols, float* __restrict along_out,
                       float* __restrict across_out, float* __restrict d_along_out,
                       float* __restrict d_across_out, float* __restrict inv_d_along_out,
                       float* __restrict vertical_out) const {
    const float fx = fx_, fy = fy_, exposure = exposure_;
    const float vx = v_.x(), vy = v_.y(), vz = v_.z(), wx = w_.x(), wy = w_.y(), wz = w_.z();
    int vertical_count = 0, crossing_count = 0;
    for (int c = 0; c < cols; ++c) {
      const float x = xs[c], z = z_row[c];
      const float inv_z = z > 0.0f ? 1.0f / std::max(kMinDepth, z) : 0.0f;
      const float flow_u =
          fx * (inv_z * (-vx + x * vz) + x * y * wx - (1.0f + x * x) * wy + y * wz);
      const float flow_v =
          fy * (inv_z * (-vy + y * vz) + (1.0f + y * y) * wx - x * y * wy - x * wz);
      const float u = c + Cut(flow_u * lead), v = r + Cut(flow_v * lead);
      const float du = Cut(-flow_u * exposure), dv = Cut(-flow_v * exposure);
      const bool vertical = std::fabs(dv) > std::fabs(du);
      float s = vertical ? v : u, t = vertical ? u : v;
      float ds = vertical ? dv : du, dt = vertical ? du : dv;
      // A path that goes back across the lines is walked from its other end.
      const bool back = dt < 0.0f;
      s = back ? s + ds : s;
      t = back ? t + dt : t;
      ds = back ? -ds : ds;
      dt = back ? -dt : dt;
      along_out[c] = s, across_out[c] = t, d_along_out[c] = ds, d_across_out[c] = dt;
      inv_d_along_out[c] = std::fabs(ds) >= kExactLengthPx ? 1.0f / ds : 0.0f;
      vertical_out[c] = vertical ? 1.0f : 0.0f;
      vertical_count += vertical;
      // (Unclamped to the image: a count to choose a loop by, not a position.)
      crossing_count += static_cast<int>(t + 0.5f) != static_cast<int>(t + dt + 0.5f);
    }
    return {vertical_count, crossing_count};
  }

  float fx_, fy_;
  Eigen::Vector3f v_, w_;  ///< the twist
  float exposure_;
};

/// Buffers kept from frame to frame (one set per thread): the row and column sums are 5 MB each.
struct Scratch {
  std::vector<LanesF> row_knots, column_knots;
  std::vector<float> xs;     ///< normalised x of each column
  std::vector<float> paths;  ///< one row's RowPaths
  std::vector<std::int32_t> run_ints;  ///< one row's SingleRuns
  std::vector<float> run_floats;
  std::vector<std::int32_t> crossing_ints;  ///< one row's Crossings
  std::vector<float> crossing_floats;
};

/// Rounds the three channels of `mean` half up into o[0..2], clamped to [0, 255] (which only
/// float error at the ends of the range can leave); kSpill: o[3] is written too (the next
/// pixel's first byte, which that pixel then overwrites), so that the store is one word.
template <bool kSpill>
inline void StorePixel(LanesF mean, std::uint8_t* o) {
  // Truncating mean + 1/2 rounds half up for mean >= -1/2 and gives at most 0 below.
  const Lanes rounded = __builtin_convertvector(mean + 0.5f, Lanes);
  std::uint32_t bytes = 0;
#if defined(__SSE2__)
  // The saturating packs clamp on the way to bytes (GCC's generic narrowing goes lane by lane).
  const __m128i words = _mm_packs_epi32(__m128i(rounded), __m128i(rounded));
  bytes = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_packus_epi16(words, words)));
#else
  for (int channel = 2; channel >= 0; --channel) {
    bytes = bytes << 8 | static_cast<std::uint32_t>(std::clamp(rounded[channel], 0, 255));
  }
#endif
  std::memcpy(o, &bytes, kSpill ? 4 : 3);  // little-endian: channel 0 first
}

}  // namespace

CameraTwist CameraTwistOnBody(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB,
                              const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& w_WB_B,
                              const Eigen::Isometry3d& X_WC) {
  const Eigen::Vector3d w_WB_W = q_WB * w_WB_B;
  const Eigen::Vector3d v_WC_W = v_WB_W + w_WB_W.cross(X_WC.translation() - p_WB);
  const Eigen::Matrix3d R_CW = X_WC.linear().transpose();
  return {R_CW * v_WC_W, R_CW * w_WB_W};
}

Eigen::Vector2d ImageVelocity(const CameraIntrinsics& k, const CameraTwist& twist, double u,
                              double v, double z) {
  const double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
  const double inv_z = z > 0.0 ? 1.0 / z : 0.0;
  const Eigen::Vector3d& t = twist.v_WC_C;
  const Eigen::Vector3d& w = twist.w_WC_C;
  const double dx =
      inv_z * (-t.x() + x * t.z()) + x * y * w.x() - (1.0 + x * x) * w.y() + y * w.z();
  const double dy =
      inv_z * (-t.y() + y * t.z()) + (1.0 + y * y) * w.x() - x * y * w.y() - x * w.z();
  return {k.fx * dx, k.fy * dy};
}

void IntegrateExposure(const cv::Mat& render_bgr, const cv::Mat& true_depth,
                       const CameraIntrinsics& k, const CameraTwist& twist,
                       const ShutterTiming& timing, cv::Mat& out) {
  if (render_bgr.type() != CV_8UC3 || true_depth.type() != CV_32FC1 ||
      render_bgr.size() != true_depth.size()) {
    throw std::invalid_argument(
        "IntegrateExposure: needs a CV_8UC3 render and a CV_32FC1 depth of the same size, got "
        "types " + std::to_string(render_bgr.type()) + " and " + std::to_string(true_depth.type()));
  }
  if (out.data == render_bgr.data) {
    throw std::invalid_argument("IntegrateExposure: `out` must not share the render's buffer");
  }
  if (!twist.v_WC_C.allFinite() || !twist.w_WC_C.allFinite() ||
      !std::isfinite(timing.exposure_s) || !std::isfinite(timing.row_readout_s)) {
    throw std::invalid_argument("IntegrateExposure: the twist and the timing must be finite");
  }
  out.create(render_bgr.size(), CV_8UC3);
  const int rows = render_bgr.rows, cols = render_bgr.cols;
  if (twist.v_WC_C.isZero(0.0) && twist.w_WC_C.isZero(0.0)) {
    render_bgr.copyTo(out);  // no image motion: every path is one point
    return;
  }
  thread_local Scratch scratch;
  const RowSums row_sums = BuildRowSums(render_bgr, scratch.row_knots);
  ColumnSums column_sums;  // built when a path first runs along the columns
  bool have_column_sums = false;
  const ImageMotion motion(k, twist, timing.exposure_s);
  scratch.xs.resize(cols);
  for (int c = 0; c < cols; ++c) scratch.xs[c] = static_cast<float>((c - k.cx) / k.fx);
  scratch.paths.resize(6 * static_cast<std::size_t>(cols));
  scratch.run_ints.resize(3 * static_cast<std::size_t>(cols));
  scratch.run_floats.resize(2 * static_cast<std::size_t>(cols));
  scratch.crossing_ints.resize(Crossings::kMaxListed * static_cast<std::size_t>(cols));
  scratch.crossing_floats.resize(Crossings::kMaxListed * static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    // The path runs from q - flow (row_time - T/2) to q - flow (row_time + T/2).
    const double row_time = (r - 0.5 * (rows - 1)) * timing.row_readout_s;
    PathCounts counts;
    const RowPaths paths = motion.FillRow(
        scratch.xs.data(), static_cast<float>((r - k.cy) / k.fy), true_depth.ptr<float>(r), r,
        static_cast<float>(0.5 * timing.exposure_s - row_time), cols, scratch.paths.data(),
        counts);
    if (counts.vertical > 0 && !have_column_sums) {
      column_sums = BuildColumnSums(render_bgr, scratch.column_knots);
      have_column_sums = true;
    }
    std::uint8_t* o = out.ptr<std::uint8_t>(r);
    // A row with paths down the columns, or whose paths mostly cross lines (a camera that
    // pitches), goes path by path.
    if (counts.vertical > 0 || 4 * counts.crossing > cols) {
      const Crossings crossings =
          FillCrossings(paths, cols, rows, scratch.crossing_ints.data(),
                        scratch.crossing_floats.data());
      for (int c = 0; c < cols; ++c) {
        const LanesF mean = paths.vertical[c] != 0.0f
                                ? MeanAlongPath(column_sums, paths, crossings, c)
                                : MeanAlongPath(row_sums, paths, crossings, c);
        c + 1 < cols ? StorePixel<true>(mean, o + 3 * c) : StorePixel<false>(mean, o + 3 * c);
      }
      continue;
    }
    // All paths along the rows, most on one line (the usual case): the ends of the one-line
    // paths are found for the whole row at once.
    const SingleRuns runs = FillSingleRuns(paths, cols, rows, scratch.run_ints.data(),
                                           scratch.run_floats.data());
    const auto mean = [&](int c) {
      if (runs.single[c] == 0) return MeanAlongPathCall(row_sums, paths, c);
      // MeanAlongPath's wide case with one run, its ends known: a row's knots follow the
      // previous row's, so a knot index is a position on line 0.
      return PathIntegral::OneRun(row_sums, row_sums.Line(0),
                                  {runs.start_knot[c], runs.start_f[c]},
                                  {runs.end_knot[c], runs.end_f[c]}) *
             paths.inv_d_along[c];
    };
    for (int c = 0; c < cols; ++c) {
      const LanesF m = mean(c);
      c + 1 < cols ? StorePixel<true>(m, o + 3 * c) : StorePixel<false>(m, o + 3 * c);
    }
  }
}

}  // namespace dve
