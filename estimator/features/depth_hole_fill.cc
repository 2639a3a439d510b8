#include "estimator/features/depth_hole_fill.h"

#include <algorithm>
#include <array>

#include "estimator/core/assert.h"

namespace dve {

void FillDepthHoles(const cv::Mat& depth, int min_valid_neighbours, cv::Mat& out) {
  DVE_DEMAND(depth.type() == CV_32FC1);
  DVE_DEMAND(min_valid_neighbours >= 1 && min_valid_neighbours <= 8);
  DVE_DEMAND(out.data == nullptr || out.data != depth.data);
  depth.copyTo(out);
  const int rows = depth.rows, cols = depth.cols;
  // A pixel misses at most 8 - min_valid_neighbours neighbours; past that it stays a hole. The
  // early exit keeps large invalid areas (beyond the D435's range) cheap.
  const int max_missing = 8 - min_valid_neighbours;
  for (int v = 1; v < rows - 1; ++v) {
    const float* up = depth.ptr<float>(v - 1);
    const float* mid = depth.ptr<float>(v);
    const float* down = depth.ptr<float>(v + 1);
    float* out_row = out.ptr<float>(v);
    for (int u = 1; u < cols - 1; ++u) {
      if (mid[u] > 0.0f) continue;
      const std::array<float, 8> neighbours = {up[u - 1], up[u],     up[u + 1],   mid[u - 1],
                                               mid[u + 1], down[u - 1], down[u], down[u + 1]};
      std::array<float, 8> valid{};
      int valid_count = 0, missing = 0;
      for (const float z : neighbours) {
        if (z > 0.0f) {
          valid[valid_count++] = z;
        } else if (++missing > max_missing) {
          break;
        }
      }
      if (missing > max_missing) continue;
      const auto median = valid.begin() + valid_count / 2;
      std::nth_element(valid.begin(), median, valid.begin() + valid_count);
      out_row[u] = *median;
    }
  }
}

}  // namespace dve
