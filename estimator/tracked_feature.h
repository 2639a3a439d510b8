#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "estimator/core/measurements.h"
#include "estimator/features/feature.h"

namespace dve {

/// One landmark the estimator tracks, as it publishes it after a frame (Estimator::
/// TrackedFeatures): a copy, so that the loop, the track audit and the video read what the
/// estimator believes without reaching into the filter's state.
///
/// Frame: the colour camera C at the filter's time (OpenCV optical: x right, y down, z forward).
struct TrackedFeature {
  std::int64_t id = -1;  ///< unique over the run
  /// Unit bearing of the landmark in C.
  Eigen::Vector3d bearing_C = Eigen::Vector3d::UnitZ();
  /// Estimated planar depth along C's optical axis [m] (the D435's z), bearing_C.z() / rho.
  double depth_m = 0.0;
  FeatureModality modality = FeatureModality::kVisual;  ///< the modality it was selected by
  int age_frames = 0;  ///< camera frames since it was initialised (0 in that frame)

  /// The pixel of its bearing [px], or nullopt when it points behind the camera.
  std::optional<Eigen::Vector2d> Pixel(const CameraIntrinsics& intrinsics) const {
    if (!(bearing_C.z() > 1e-6)) return std::nullopt;
    return intrinsics.Project(bearing_C);
  }
};

using TrackedFeatureList = std::vector<TrackedFeature>;

}  // namespace dve
