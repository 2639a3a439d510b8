#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace dve::mapping {

/// Distances from the voxels of one map to the nearest voxel of another [m]. The median and
/// p90 interpolate linearly between order statistics (numpy's default percentile). When the
/// other map is empty every distance is +infinity.
struct DistanceStatistics {
  std::size_t count = 0;        ///< voxels measured
  double mean_m = 0.0;
  double median_m = 0.0;
  double p90_m = 0.0;           ///< 90th percentile
  double max_m = 0.0;
  double within_2_voxels = 0.0; ///< share of distances <= 2 voxel edges (+ 1e-5), in [0, 1]
};

/// How an estimated map compares with the reference map of the same run, as the standard
/// reconstruction benchmarks score a reconstruction: accuracy measures from the estimate to the
/// reference (is what was mapped where it belongs?), completeness from the reference to the
/// estimate (was everything mapped?). A plain struct, for run metrics and study columns.
struct MapMetrics {
  double voxel_m = 0.0;                ///< voxel edge of both maps [m]
  std::size_t estimate_voxels = 0;     ///< occupied voxels of the estimated map
  std::size_t reference_voxels = 0;    ///< occupied voxels of the reference map
  DistanceStatistics accuracy;         ///< estimate -> nearest reference voxel
  DistanceStatistics completeness;     ///< reference -> nearest estimate voxel
};

/// The metrics with the distance of every voxel, in the order of the input points.
struct MapComparison {
  MapMetrics metrics;
  std::vector<double> estimate_error_m;   ///< per estimate point: accuracy distance [m]
  std::vector<double> reference_error_m;  ///< per reference point: completeness distance [m]
};

/// Nearest-neighbour distances between two point sets in one frame (voxel centres in W [m]),
/// through nanoflann k-d trees.
MapComparison CompareMaps(const std::vector<Eigen::Vector3d>& estimate_W,
                          const std::vector<Eigen::Vector3d>& reference_W, double voxel_m);

/// Distance from each `query` point to its nearest `target` point [m] (+infinity when
/// `target` is empty).
std::vector<double> NearestDistances(const std::vector<Eigen::Vector3d>& query,
                                     const std::vector<Eigen::Vector3d>& target);

/// The statistics of `distances_m` with the 2-voxel share for `voxel_m`.
DistanceStatistics SummarizeDistances(std::vector<double> distances_m, double voxel_m);

}  // namespace dve::mapping
