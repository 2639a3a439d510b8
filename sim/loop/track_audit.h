#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <unordered_map>
#include <vector>

#include "estimator/core/measurements.h"
#include "estimator/tracked_feature.h"

namespace dve {

/// How far the estimator's tracked features are from where their landmarks truly are, in one
/// frame.
struct TrackAuditStats {
  int audited = 0;        ///< tracked features with a known landmark, in front of the camera
  int off = 0;            ///< of those, more than the threshold from the truth
  double median_px = 0.0; ///< median distance of the estimated from the true pixel [px]
  double max_px = 0.0;    ///< largest distance [px]
};

/// A ground-truth check of feature tracks that only a simulator can make. When a feature id
/// first appears it is tied to the world point that the noise-free rendered depth shows at its
/// pixel, on the nearest surface of its 3x3 neighbourhood: a feature on an occluding edge
/// belongs to the nearer surface, while its own pixel may show the background behind it. From
/// then on, the pixel of its estimated bearing is compared with that point's projection
/// through the true camera pose. A track that has slid along an edge or jumped to
/// another point shows up as "off", whether or not the filter's gate noticed.
class TrackAudit {
 public:
  explicit TrackAudit(double off_threshold_px = 3.0) : off_threshold_px_(off_threshold_px) {}

  /// `tracked`: the estimator's features after this frame's update; `true_depth_m`: the
  /// render's planar depth (CV_32FC1, 0 where none); `X_WC`: the true pose of the optical
  /// frame C in W. Landmarks of features no longer tracked are forgotten.
  TrackAuditStats Update(const TrackedFeatureList& tracked,
                         const CameraIntrinsics& intrinsics, const cv::Mat& true_depth_m,
                         const Eigen::Isometry3d& X_WC);

 private:
  double off_threshold_px_;
  std::unordered_map<std::int64_t, Eigen::Vector3d> landmarks_W_;  ///< by feature id [m]
};

}  // namespace dve
