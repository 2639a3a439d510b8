#include "estimator/features/keypoint_depth.h"

#include <algorithm>
#include <array>

#include "estimator/core/assert.h"

namespace dve {

KeypointDepth PixelDepth(const cv::Mat& depth, int u, int v) {
  KeypointDepth out;
  if (u < 0 || v < 0 || u >= depth.cols || v >= depth.rows) return out;
  const float z = depth.at<float>(v, u);
  if (z > 0.0f) out.depth_m = z;
  return out;
}

KeypointDepth ForegroundDepth(const cv::Mat& depth, int u, int v, int radius_px,
                              const StereoDepthSpec& stereo) {
  constexpr int kMaxRadius = 7;
  DVE_DEMAND(radius_px >= 0 && radius_px <= kMaxRadius);
  std::array<float, (2 * kMaxRadius + 1) * (2 * kMaxRadius + 1)> valid;
  int n = 0;
  for (int y = std::max(v - radius_px, 0); y <= std::min(v + radius_px, depth.rows - 1); ++y) {
    const float* row = depth.ptr<float>(y);
    for (int x = std::max(u - radius_px, 0); x <= std::min(u + radius_px, depth.cols - 1); ++x) {
      if (row[x] > 0.0f) valid[n++] = row[x];
    }
  }
  KeypointDepth out;
  if (n == 0) return out;
  std::sort(valid.begin(), valid.begin() + n);
  const double nearest = valid[0];
  const double gap = 4.0 * stereo.DepthSigma(nearest);
  const int cluster = static_cast<int>(
      std::upper_bound(valid.begin(), valid.begin() + n, static_cast<float>(nearest + gap)) -
      valid.begin());
  out.depth_m = valid[cluster / 2];  // the upper median of the cluster, which is sorted
  const double behind = valid[n - 1] - out.depth_m;
  if (cluster < n && behind > gap) out.edge_step_m = behind;
  return out;
}

}  // namespace dve
