#include "estimator/features/depth_score.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "estimator/core/assert.h"
#include "estimator/core/vector_clones.h"

namespace dve {
namespace {

struct Candidate {
  int u, v;
  float value;
};

// Direction of the Sobel gradient folded into [0, 90] deg; false if a pixel of the 3x3 window
// is invalid or the gradient vanishes.
bool FoldedGradientAngleDeg(const cv::Mat& depth, int u, int v, double& angle_deg) {
  float z[3][3];
  for (int dv = -1; dv <= 1; ++dv) {
    const float* row = depth.ptr<float>(v + dv);
    for (int du = -1; du <= 1; ++du) {
      z[dv + 1][du + 1] = row[u + du];
      if (!(row[u + du] > 0.0f)) return false;
    }
  }
  const double gx = (z[0][2] + 2.0 * z[1][2] + z[2][2]) - (z[0][0] + 2.0 * z[1][0] + z[2][0]);
  const double gy = (z[2][0] + 2.0 * z[2][1] + z[2][2]) - (z[0][0] + 2.0 * z[0][1] + z[0][2]);
  if (gx == 0.0 && gy == 0.0) return false;
  angle_deg = std::atan2(std::fabs(gy), std::fabs(gx)) * 180.0 / M_PI;
  return true;
}

/// Eq. 1 for the inner pixels 1 .. cols - 2 of one row (`up`, `mid`, `down`: the depth rows
/// about it), branch-free (& rather than &&) so that the compiler vectorises it; an invalid
/// pixel among those used zeroes the result. `n`: the neighbour count as a float, `k`: e(z) =
/// k z^2.
DVE_VECTOR_CLONES
void Eq1Row(const float* __restrict up, const float* __restrict mid,
            const float* __restrict down, int cols, int neighbours, float n, float k,
            float* __restrict lap_row, float* __restrict clip_row) {
  if (neighbours == 4) {
    for (int u = 1; u < cols - 1; ++u) {
      const float z = mid[u], zl = mid[u - 1], zr = mid[u + 1], zu = up[u], zd = down[u];
      const bool valid = (z > 0.0f) & (zl > 0.0f) & (zr > 0.0f) & (zu > 0.0f) & (zd > 0.0f);
      const float laplacian = zl + zr + zu + zd - n * z;
      const float score = laplacian - k * (zl * zl + zr * zr + zu * zu + zd * zd);
      lap_row[u] = valid ? laplacian : 0.0f;
      clip_row[u] = (valid & (score > 0.0f)) ? score : 0.0f;
    }
    return;
  }
  for (int u = 1; u < cols - 1; ++u) {
    const float z = mid[u];
    const float a = up[u - 1], b = up[u], c = up[u + 1], d = mid[u - 1], e = mid[u + 1],
                f = down[u - 1], g = down[u], h = down[u + 1];
    const bool valid = (z > 0.0f) & (a > 0.0f) & (b > 0.0f) & (c > 0.0f) & (d > 0.0f) &
                       (e > 0.0f) & (f > 0.0f) & (g > 0.0f) & (h > 0.0f);
    const float laplacian = a + b + c + d + e + f + g + h - n * z;
    const float score =
        laplacian - k * (a * a + b * b + c * c + d * d + e * e + f * f + g * g + h * h);
    lap_row[u] = valid ? laplacian : 0.0f;
    clip_row[u] = (valid & (score > 0.0f)) ? score : 0.0f;
  }
}

}  // namespace

DepthScores ComputeDepthScores(const cv::Mat& depth, const DepthScoreConfig& config) {
  DepthScores out;
  ComputeDepthScores(depth, config, out);
  return out;
}

void ComputeDepthScores(const cv::Mat& depth, const DepthScoreConfig& config, DepthScores& out) {
  DVE_DEMAND(depth.type() == CV_32FC1);
  const int rows = depth.rows, cols = depth.cols;
  for (cv::Mat* image : {&out.laplacian, &out.clipped}) image->create(depth.size(), CV_32FC1);
  out.points.clear();
  if (rows < 3 || cols < 3) {
    out.laplacian.setTo(0.0f);
    out.clipped.setTo(0.0f);
    return;
  }
  // The loop below writes every interior pixel; the one-pixel frame scores 0.
  for (cv::Mat* image : {&out.laplacian, &out.clipped}) {
    image->row(0).setTo(0.0f);
    image->row(rows - 1).setTo(0.0f);
    image->col(0).setTo(0.0f);
    image->col(cols - 1).setTo(0.0f);
  }

  const float n = static_cast<float>(config.laplacian_neighbours);
  // e(z) = k z^2 with k = subpixel / (focal * baseline).
  const float k = static_cast<float>(config.DepthError(1.0));

  std::vector<Candidate> positive;
  for (int v = 1; v < rows - 1; ++v) {
    float* clip_row = out.clipped.ptr<float>(v);
    Eq1Row(depth.ptr<float>(v - 1), depth.ptr<float>(v), depth.ptr<float>(v + 1), cols,
           config.laplacian_neighbours, n, k, out.laplacian.ptr<float>(v), clip_row);
    // The positive scores, in raster order; two clear ones skipped at a time (a score is
    // +0.0f or positive, so a clear pair is all zero bits), as most pixels have none.
    int u = 1;
    for (; u + 2 <= cols - 1; u += 2) {
      std::uint64_t pair;
      std::memcpy(&pair, clip_row + u, sizeof pair);
      if (pair == 0) continue;
      if (clip_row[u] > 0.0f) positive.push_back({u, v, clip_row[u]});
      if (clip_row[u + 1] > 0.0f) positive.push_back({u + 1, v, clip_row[u + 1]});
    }
    if (u < cols - 1 && clip_row[u] > 0.0f) positive.push_back({u, v, clip_row[u]});
  }

  // Non-maximum suppression over a (2r+1)^2 window; equal values are broken in raster order
  // (the earliest wins), so a plateau keeps exactly one point.
  const int r = config.nms_radius_px;
  std::vector<Candidate> kept;
  float best = 0.0f;
  for (const Candidate& c : positive) {
    bool is_max = true;
    for (int dv = -r; dv <= r && is_max; ++dv) {
      const int vv = c.v + dv;
      if (vv < 0 || vv >= rows) continue;
      const float* row = out.clipped.ptr<float>(vv);
      for (int du = -r; du <= r; ++du) {
        const int uu = c.u + du;
        if (uu < 0 || uu >= cols || (du == 0 && dv == 0)) continue;
        const bool earlier = dv < 0 || (dv == 0 && du < 0);
        if (row[uu] > c.value || (earlier && row[uu] == c.value)) {
          is_max = false;
          break;
        }
      }
    }
    if (!is_max) continue;
    double angle_deg = 0.0;
    if (!FoldedGradientAngleDeg(depth, c.u, c.v, angle_deg)) continue;
    if (angle_deg < config.min_gradient_angle_deg || angle_deg > config.max_gradient_angle_deg) {
      continue;
    }
    kept.push_back(c);
    best = std::max(best, c.value);
  }
  for (const Candidate& c : kept) out.points.push_back({c.u, c.v, c.value / best});
}

}  // namespace dve
