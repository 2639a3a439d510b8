#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "estimator/core/measurements.h"

namespace octomap {
class OcTree;
}

/// 3-D maps fused from depth images, and their error against a reference (sim/mapping).
namespace dve::mapping {

/// An OctoMap occupancy octree fused from registered depth images.
///
/// Each image is sampled on a pixel grid whose step keeps neighbouring samples within one voxel
/// of each other at max_range_m (step = floor(voxel_m fx / max_range_m), at least 1), so the
/// subsampling leaves no gaps in a surface. Samples with depth in (0, max_range_m] become
/// points in W, and every voxel hit by one or more points of the image gets one OctoMap hit
/// update (OctoMap's own "discretize" rule). Free space is not ray-cast: on this project's CPUs
/// insertPointCloud took about 0.45 s for one image sampled every 4 px, against about 4 ms for
/// the hits, so the map is the fused surface, which is what the map error compares.
class OccupancyMap {
 public:
  OccupancyMap(double voxel_m, double max_range_m);
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;

  /// Fuses one depth image: CV_32FC1 planar depth along the optical axis of C [m], 0 where
  /// there is no return, registered to a camera with `intrinsics`, seen from X_WC. Throws
  /// std::invalid_argument when the image's type or size does not match the intrinsics.
  void InsertDepth(const cv::Mat& depth_m, const CameraIntrinsics& intrinsics,
                   const Eigen::Isometry3d& X_WC);

  /// Centres of the occupied leaf voxels in W [m], in the octree's (deterministic) order.
  std::vector<Eigen::Vector3d> OccupiedCentres_W() const;

  /// Writes the map as an OctoMap binary file (.bt, max-likelihood occupancy, what octovis and
  /// octomap_server read), through a temporary name and a rename. Throws std::runtime_error.
  void WriteBinary(const std::string& path) const;

  double voxel_m() const { return voxel_m_; }
  double max_range_m() const { return max_range_m_; }
  /// Depth images fused so far.
  std::size_t images() const { return images_; }
  /// The pixel step of the sampling grid for `intrinsics` (see the class comment).
  int PixelStep(const CameraIntrinsics& intrinsics) const;

 private:
  double voxel_m_;
  double max_range_m_;
  std::size_t images_ = 0;
  // Updated lazily (leaves only); inner nodes are brought up to date before writing.
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace dve::mapping
