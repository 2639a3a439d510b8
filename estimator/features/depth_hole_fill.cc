#include "estimator/features/depth_hole_fill.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "estimator/core/assert.h"
#include "estimator/core/vector_clones.h"

namespace dve {

namespace {

/// valid[u] = 1 where pixel u of a row has a return (branch-free, so that it vectorises).
DVE_VECTOR_CLONES
void ValidMask(const float* __restrict z, int cols, std::uint8_t* __restrict valid) {
  for (int u = 0; u < cols; ++u) valid[u] = static_cast<std::uint8_t>(z[u] > 0.0f);
}

/// valid[u] = number of pixels with a return among the 8 neighbours of inner pixel u of a row
/// (1 .. cols - 2), from the rows' masks, and fill[u] = 1 where u itself has none and at least
/// min_valid of them do; byte arithmetic without a branch, so that it vectorises 16 or 32
/// pixels an instruction: most holes are in large invalid areas (beyond the D435's range) and
/// are settled by this count alone.
DVE_VECTOR_CLONES
void CountValidNeighbours(const std::uint8_t* __restrict up, const std::uint8_t* __restrict mid,
                          const std::uint8_t* __restrict down, int cols, int min_valid,
                          std::uint8_t* __restrict valid, std::uint8_t* __restrict fill) {
  for (int u = 1; u + 1 < cols; ++u) {
    const std::uint8_t count = static_cast<std::uint8_t>(
        up[u - 1] + up[u] + up[u + 1] + mid[u - 1] + mid[u + 1] + down[u - 1] + down[u] +
        down[u + 1]);
    valid[u] = count;
    fill[u] = static_cast<std::uint8_t>((mid[u] == 0) & (count >= min_valid));
  }
}

/// The 19-comparator network that sorts eight values ascending, branch-free: a selection by
/// comparisons mispredicts on every hole. (It sorts all 256 inputs of 0s and 1s, and so, by
/// the 0-1 principle, every input.) `order(i, j)` puts the smaller of values i and j into i.
template <typename Order>
void SortingNetworkOfEight(const Order& order) {
  order(0, 2), order(1, 3), order(4, 6), order(5, 7);
  order(0, 4), order(1, 5), order(2, 6), order(3, 7);
  order(0, 1), order(2, 3), order(4, 5), order(6, 7);
  order(2, 4), order(3, 5);
  order(1, 4), order(3, 6);
  order(1, 2), order(3, 4), order(5, 6);
}

/// The 8 neighbours of inner pixel u (up-left to down-right), invalid ones as +inf so that
/// they sort last.
std::array<float, 8> Neighbours(const float* up, const float* mid, const float* down, int u) {
  std::array<float, 8> z = {up[u - 1],  up[u],       up[u + 1], mid[u - 1],
                            mid[u + 1], down[u - 1], down[u],   down[u + 1]};
  for (float& value : z) value = value > 0.0f ? value : std::numeric_limits<float>::infinity();
  return z;
}

/// The filled value of inner pixel u: the median of its `valid_count` valid neighbours.
float MedianOfValidNeighbours(const float* up, const float* mid, const float* down, int u,
                              int valid_count) {
  std::array<float, 8> z = Neighbours(up, mid, down, u);
  SortingNetworkOfEight([&z](int i, int j) {
    const float lo = std::min(z[i], z[j]), hi = std::max(z[i], z[j]);
    z[i] = lo;
    z[j] = hi;
  });
  return z[valid_count / 2];  // the valid ones are the first valid_count
}

#if defined(__SSE2__)
constexpr int kLanes = 4;  ///< pixels sorted side by side, one per SSE lane

/// MedianOfValidNeighbours of the four inner pixels u .. u + 3 at once, each comparator one
/// min and one max over the lanes: out[j] is pixel u + j's.
void MediansOfValidNeighbours(const float* up, const float* mid, const float* down, int u,
                              const std::uint8_t* valid_count, float* out) {
  const __m128 zero = _mm_setzero_ps();
  const __m128 inf = _mm_set1_ps(std::numeric_limits<float>::infinity());
  const auto load = [&](const float* p) {
    const __m128 z = _mm_loadu_ps(p);
    const __m128 valid = _mm_cmpgt_ps(z, zero);
    return _mm_or_ps(_mm_and_ps(valid, z), _mm_andnot_ps(valid, inf));
  };
  __m128 z[8] = {load(up + u - 1),  load(up + u),      load(up + u + 1), load(mid + u - 1),
                 load(mid + u + 1), load(down + u - 1), load(down + u), load(down + u + 1)};
  SortingNetworkOfEight([&z](int i, int j) {
    const __m128 lo = _mm_min_ps(z[i], z[j]), hi = _mm_max_ps(z[i], z[j]);
    z[i] = lo;
    z[j] = hi;
  });
  alignas(16) float sorted[8][kLanes];
  for (int k = 0; k < 8; ++k) _mm_store_ps(sorted[k], z[k]);
  for (int j = 0; j < kLanes; ++j) out[j] = sorted[valid_count[u + j] / 2][j];
}
#endif

}  // namespace

void FillDepthHoles(const cv::Mat& depth, int min_valid_neighbours, cv::Mat& out) {
  DVE_DEMAND(depth.type() == CV_32FC1);
  DVE_DEMAND(min_valid_neighbours >= 1 && min_valid_neighbours <= 8);
  DVE_DEMAND(out.data == nullptr || out.data != depth.data);
  depth.copyTo(out);
  const int rows = depth.rows, cols = depth.cols;
  if (rows < 3) return;
  std::vector<std::uint8_t> valid_count(cols), to_fill(cols, 0);
  // The validity masks of rows v - 1, v and v + 1, in a ring of three.
  std::vector<std::uint8_t> masks(3 * static_cast<std::size_t>(cols));
  const auto mask_of = [&](int v) {
    return masks.data() + (v % 3) * static_cast<std::size_t>(cols);
  };
  ValidMask(depth.ptr<float>(0), cols, mask_of(0));
  ValidMask(depth.ptr<float>(1), cols, mask_of(1));
  for (int v = 1; v < rows - 1; ++v) {
    const float* up = depth.ptr<float>(v - 1);
    const float* mid = depth.ptr<float>(v);
    const float* down = depth.ptr<float>(v + 1);
    float* out_row = out.ptr<float>(v);
    ValidMask(down, cols, mask_of(v + 1));
    CountValidNeighbours(mask_of(v - 1), mask_of(v), mask_of(v + 1), cols, min_valid_neighbours,
                         valid_count.data(), to_fill.data());
    int u = 1;
#if defined(__SSE2__)
    // Four pixels at a time where any of them is to be filled, eight flags checked at once;
    // the last few one by one.
    const auto fill_four = [&](int w) {
      std::uint32_t flags;
      std::memcpy(&flags, to_fill.data() + w, sizeof flags);
      if (flags == 0) return;
      float medians[kLanes];
      MediansOfValidNeighbours(up, mid, down, w, valid_count.data(), medians);
      for (int j = 0; j < kLanes; ++j) {
        if (to_fill[w + j]) out_row[w + j] = medians[j];
      }
    };
    for (; u + 2 * kLanes < cols; u += 2 * kLanes) {
      std::uint64_t eight_flags;
      std::memcpy(&eight_flags, to_fill.data() + u, sizeof eight_flags);
      if (eight_flags == 0) continue;  // most pixels: valid, or a hole too large to fill
      fill_four(u);
      fill_four(u + kLanes);
    }
    for (; u + kLanes < cols; u += kLanes) fill_four(u);
#endif
    for (; u < cols - 1; ++u) {
      if (to_fill[u]) out_row[u] = MedianOfValidNeighbours(up, mid, down, u, valid_count[u]);
    }
  }
}

}  // namespace dve
