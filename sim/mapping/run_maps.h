#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "estimator/core/measurements.h"
#include "sim/mapping/map_error.h"
#include "sim/mapping/occupancy_map.h"
#include "sim/scenario/mapping_config.h"

namespace dve::mapping {

/// Both maps of a run, scored: their occupied voxel centres in W [m] and the comparison.
struct ScoredMaps {
  std::vector<Eigen::Vector3d> estimate_W;
  std::vector<Eigen::Vector3d> reference_W;
  MapComparison comparison;
};

/// The two maps of an estimator run (scenario key `mapping`): the estimated map fuses the depth
/// the estimator received at the camera poses of its estimate; the reference map fuses the
/// noise-free depth at the true camera poses. Both use the same voxels and range, so their
/// difference is what the estimate and the depth noise did to the map.
class RunMaps {
 public:
  explicit RunMaps(const MappingConfig& config);

  /// Offers one camera frame; every mapping.frame_step-th, from the first, is fused into both
  /// maps. Depth images: CV_32FC1 planar depth [m], 0 = none,
  /// registered to the camera with `intrinsics`.
  void Insert(const cv::Mat& depth_m, const cv::Mat& true_depth_m,
              const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_WC_estimate,
              const Eigen::Isometry3d& X_WC_true);

  /// The voxel centres of both maps and their accuracy and completeness.
  ScoredMaps Score() const;

  /// Writes into `run_dir`: map_estimate.ply and map_reference.ply (coloured by their
  /// errors), map_estimate.bt and map_reference.bt (OctoMap), and map_estimate.png (the
  /// estimated map's top and oblique views, up to 0.5 m above the highest true camera
  /// position). Each file through a temporary name; throws std::runtime_error.
  void Write(const ScoredMaps& maps, const std::string& run_dir) const;

  const OccupancyMap& estimate() const { return estimate_; }
  const OccupancyMap& reference() const { return reference_; }
  /// Wall time spent in Insert so far [s].
  double insert_wall_s() const { return insert_wall_s_; }

 private:
  OccupancyMap estimate_;
  OccupancyMap reference_;
  int frame_step_;
  long frames_offered_ = 0;
  double max_camera_height_m_ = -1e9;  // highest true camera position so far, z in W [m]
  double insert_wall_s_ = 0.0;
};

}  // namespace dve::mapping
