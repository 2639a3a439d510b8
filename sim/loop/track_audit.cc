#include "sim/loop/track_audit.h"

#include <algorithm>
#include <cmath>

#include "estimator/filter/bearing.h"

namespace dve {

TrackAuditStats TrackAudit::Update(const std::vector<filter::FeatureSlot>& slots,
                                   const CameraIntrinsics& k, const cv::Mat& true_depth_m,
                                   const Eigen::Isometry3d& X_WC) {
  std::unordered_map<std::int64_t, Eigen::Vector3d> kept;
  std::vector<double> errors_px;
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  for (const filter::FeatureSlot& slot : slots) {
    if (!slot.active) continue;
    const filter::PixelPrediction estimated = filter::ProjectBearing(k, slot.x[0], slot.x[1]);
    if (!estimated.valid) continue;
    const auto known = landmarks_W_.find(slot.id);
    if (known == landmarks_W_.end()) {
      // First seen: the slot's pixel is its detection's; tie it to the true surface there.
      const int u = static_cast<int>(std::lround(estimated.uv_px.x()));
      const int v = static_cast<int>(std::lround(estimated.uv_px.y()));
      if (u < 0 || v < 0 || u >= true_depth_m.cols || v >= true_depth_m.rows) continue;
      const double z = true_depth_m.at<float>(v, u);
      if (!(z > 0.0)) continue;
      const Eigen::Vector3d p_C((u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z);
      kept.emplace(slot.id, X_WC * p_C);
      continue;
    }
    kept.emplace(slot.id, known->second);
    const Eigen::Vector3d p_C = X_CW * known->second;
    if (!(p_C.z() > 0.0)) continue;
    errors_px.push_back((k.Project(p_C) - estimated.uv_px).norm());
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
