#include "sim/loop/track_audit.h"

#include <algorithm>
#include <cmath>

namespace dve {

TrackAuditStats TrackAudit::Update(const TrackedFeatureList& tracked,
                                   const CameraIntrinsics& k, const cv::Mat& true_depth_m,
                                   const Eigen::Isometry3d& X_WC) {
  std::unordered_map<std::int64_t, Eigen::Vector3d> kept;
  std::vector<double> errors_px;
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  for (const TrackedFeature& feature : tracked) {
    const std::optional<Eigen::Vector2d> estimated = feature.Pixel(k);
    if (!estimated) continue;
    const auto known = landmarks_W_.find(feature.id);
    if (known == landmarks_W_.end()) {
      // First seen: the feature's pixel is its detection's; tie it to the true surface there.
      const int u = static_cast<int>(std::lround(estimated->x()));
      const int v = static_cast<int>(std::lround(estimated->y()));
      if (u < 0 || v < 0 || u >= true_depth_m.cols || v >= true_depth_m.rows) continue;
      // The nearest surface of the 3x3 neighbourhood: a feature on an occluding edge is the
      // edge of the nearer surface (the front end takes its depth from there), while the
      // centre pixel may show the background behind it.
      double z = INFINITY;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || vv < 0 || uu >= true_depth_m.cols || vv >= true_depth_m.rows) continue;
          const double zz = true_depth_m.at<float>(vv, uu);
          if (zz > 0.0) z = std::min(z, zz);
        }
      }
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d p_C((u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z);
      kept.emplace(feature.id, X_WC * p_C);
      continue;
    }
    kept.emplace(feature.id, known->second);
    const Eigen::Vector3d p_C = X_CW * known->second;
    if (!(p_C.z() > 0.0)) continue;
    errors_px.push_back((k.Project(p_C) - *estimated).norm());
  }
  landmarks_W_ = std::move(kept);

  TrackAuditStats stats;
  stats.audited = static_cast<int>(errors_px.size());
  if (errors_px.empty()) return stats;
  std::sort(errors_px.begin(), errors_px.end());
  stats.off = static_cast<int>(errors_px.end() -
                               std::upper_bound(errors_px.begin(), errors_px.end(),
                                                off_threshold_px_));
  stats.median_px = errors_px[errors_px.size() / 2];
  stats.max_px = errors_px.back();
  return stats;
}

}  // namespace dve
