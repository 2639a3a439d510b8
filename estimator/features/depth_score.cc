#include "estimator/features/depth_score.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "estimator/core/assert.h"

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

}  // namespace

DepthScores ComputeDepthScores(const cv::Mat& depth, const DepthScoreConfig& config) {
  DVE_DEMAND(depth.type() == CV_32FC1);
  const int rows = depth.rows, cols = depth.cols;
  DepthScores out;
  out.laplacian = cv::Mat::zeros(depth.size(), CV_32FC1);
  out.clipped = cv::Mat::zeros(depth.size(), CV_32FC1);
  out.score = cv::Mat::zeros(depth.size(), CV_32FC1);
  if (rows < 3 || cols < 3) return out;

  static constexpr int kCross[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  static constexpr int kSquare[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0},
                                        {1, 0},   {-1, 1}, {0, 1},  {1, 1}};
  const int n = config.laplacian_neighbours;
  const int(*offsets)[2] = n == 4 ? kCross : kSquare;
  // e(z) = k z^2 with k = subpixel / (focal * baseline).
  const double k = config.DepthError(1.0);

  std::vector<Candidate> positive;
  for (int v = 1; v < rows - 1; ++v) {
    const float* centre_row = depth.ptr<float>(v);
    float* lap_row = out.laplacian.ptr<float>(v);
    float* clip_row = out.clipped.ptr<float>(v);
    for (int u = 1; u < cols - 1; ++u) {
      const double z = centre_row[u];
      if (!(z > 0.0)) continue;
      double sum = 0.0, sum_sq = 0.0;
      bool valid = true;
      for (int i = 0; i < n; ++i) {
        const double zi = depth.ptr<float>(v + offsets[i][1])[u + offsets[i][0]];
        if (!(zi > 0.0)) {
          valid = false;
          break;
        }
        sum += zi;
        sum_sq += zi * zi;
      }
      if (!valid) continue;
      const double laplacian = sum - n * z;
      lap_row[u] = static_cast<float>(laplacian);
      const double score = laplacian - k * sum_sq;
      if (score > 0.0) {
        clip_row[u] = static_cast<float>(score);
        positive.push_back({u, v, static_cast<float>(score)});
      }
    }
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
  for (const Candidate& c : kept) out.score.at<float>(c.v, c.u) = c.value / best;
  return out;
}

}  // namespace dve
