#include "estimator/features/valid_depth_smoothing.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "estimator/core/assert.h"
#include "estimator/core/vector_clones.h"

namespace dve {
namespace {

/// A row ready for the sums, `h` border copies on each side: `value` the depth where valid
/// and 0 elsewhere, `invalid` 1 where invalid.
DVE_VECTOR_CLONES
void CleanRow(const float* __restrict z, int cols, int h, double* __restrict value,
              std::int16_t* __restrict invalid) {
  const auto clean = [](float zc, double& v, std::int16_t& n) {
    const bool valid = zc > 0.0f;
    v = valid ? double(zc) : 0.0;
    n = static_cast<std::int16_t>(!valid);
  };
  for (int c = 0; c < cols; ++c) clean(z[c], value[h + c], invalid[h + c]);
  for (int k = 0; k < h; ++k) {
    clean(z[0], value[k], invalid[k]);
    clean(z[cols - 1], value[h + cols + k], invalid[h + cols + k]);
  }
}

/// The column sums move down a row: row `entering` joins, row `leaving` goes (exact, so the
/// running sum stays the sum of its 2 h + 1 rows).
DVE_VECTOR_CLONES
void MoveColumnSums(const double* __restrict entering_value,
                    const std::int16_t* __restrict entering_invalid,
                    const double* __restrict leaving_value,
                    const std::int16_t* __restrict leaving_invalid, int width,
                    double* __restrict value_sum, std::int16_t* __restrict invalid_sum) {
  for (int c = 0; c < width; ++c) {
    value_sum[c] += entering_value[c] - leaving_value[c];
    invalid_sum[c] = static_cast<std::int16_t>(invalid_sum[c] + entering_invalid[c] -
                                               leaving_invalid[c]);
  }
}

/// One output row: the horizontal sums of 2 h + 1 column sums, scaled, or 0 where any pixel
/// of the box is invalid. `total`, `total_invalid`: scratch rows of `cols`.
DVE_VECTOR_CLONES
void BoxRow(const double* __restrict value_sum, const std::int16_t* __restrict invalid_sum,
            int cols, int h, double scale, double* __restrict total,
            std::int16_t* __restrict total_invalid, float* __restrict out) {
  std::copy(value_sum, value_sum + cols, total);
  std::copy(invalid_sum, invalid_sum + cols, total_invalid);
  for (int k = 1; k <= 2 * h; ++k) {
    for (int c = 0; c < cols; ++c) {
      total[c] += value_sum[c + k];
      total_invalid[c] = static_cast<std::int16_t>(total_invalid[c] + invalid_sum[c + k]);
    }
  }
  for (int c = 0; c < cols; ++c) {
    out[c] = total_invalid[c] > 0 ? 0.0f : static_cast<float>(total[c] * scale);
  }
}

}  // namespace

void SmoothValidDepth(const cv::Mat& depth, int half_size_px, cv::Mat& out) {
  DVE_DEMAND(depth.type() == CV_32FC1);
  DVE_DEMAND(half_size_px >= 1);
  DVE_DEMAND(out.data == nullptr || out.data != depth.data);
  const int rows = depth.rows, cols = depth.cols, h = half_size_px;
  out.create(depth.size(), CV_32FC1);
  if (rows == 0 || cols == 0) return;
  // Image rows -h .. rows + h (clamped) are cleaned once each into a ring of 2 h + 2 slots:
  // the 2 h + 1 rows of the current box and the one that leaves it next.
  const int width = cols + 2 * h, slots = 2 * h + 2;
  std::vector<double> ring_value(static_cast<std::size_t>(slots) * width);
  std::vector<std::int16_t> ring_invalid(ring_value.size());
  const auto slot_of = [&](int image_row) {
    return static_cast<std::size_t>((image_row + slots) % slots) * width;
  };
  const auto clean = [&](int image_row) {
    const std::size_t slot = slot_of(image_row);
    CleanRow(depth.ptr<float>(std::clamp(image_row, 0, rows - 1)), cols, h,
             ring_value.data() + slot, ring_invalid.data() + slot);
  };
  std::vector<double> value_sum(width, 0.0), total(cols);
  std::vector<std::int16_t> invalid_sum(width, 0), total_invalid(cols);
  const std::vector<double> no_value(width, 0.0);
  const std::vector<std::int16_t> no_invalid(width, 0);
  for (int r = -h; r <= h; ++r) {
    clean(r);
    MoveColumnSums(ring_value.data() + slot_of(r), ring_invalid.data() + slot_of(r),
                   no_value.data(), no_invalid.data(), width, value_sum.data(),
                   invalid_sum.data());
  }
  const double scale = 1.0 / ((2 * h + 1) * (2 * h + 1));
  for (int r = 0; r < rows; ++r) {
    BoxRow(value_sum.data(), invalid_sum.data(), cols, h, scale, total.data(),
           total_invalid.data(), out.ptr<float>(r));
    if (r + 1 == rows) break;
    clean(r + h + 1);
    MoveColumnSums(ring_value.data() + slot_of(r + h + 1), ring_invalid.data() + slot_of(r + h + 1),
                   ring_value.data() + slot_of(r - h), ring_invalid.data() + slot_of(r - h),
                   width, value_sum.data(), invalid_sum.data());
  }
}

}  // namespace dve
