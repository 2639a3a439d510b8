#include "sim/mapping/map_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>
#include <numeric>

namespace dve::mapping {
namespace {

constexpr double kFloatTolerance = 1e-5;  // relative; float's epsilon is 1.2e-7

// nanoflann's dataset interface over a vector of points.
struct PointCloud {
  const std::vector<Eigen::Vector3d>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t index, std::size_t dim) const { return points[index][dim]; }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox&) const {
    return false;  // let nanoflann compute it
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, PointCloud>, PointCloud, 3, std::size_t>;

// numpy.percentile's default: linear interpolation between the order statistics around
// q (n - 1). `sorted` is ascending and not empty.
double Percentile(const std::vector<double>& sorted, double q) {
  const double rank = q * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = rank - static_cast<double>(below);
  if (fraction == 0.0) return sorted[below];
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

}  // namespace

std::vector<double> NearestDistances(const std::vector<Eigen::Vector3d>& query,
                                     const std::vector<Eigen::Vector3d>& target) {
  std::vector<double> distances(query.size(), std::numeric_limits<double>::infinity());
  if (target.empty()) return distances;
  const PointCloud cloud{target};
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  for (std::size_t i = 0; i < query.size(); ++i) {
    std::size_t nearest = 0;
    double squared_distance = 0.0;
    tree.knnSearch(query[i].data(), 1, &nearest, &squared_distance);
    distances[i] = std::sqrt(squared_distance);
  }
  return distances;
}

DistanceStatistics SummarizeDistances(std::vector<double> distances_m, double voxel_m) {
  DistanceStatistics s;
  s.count = distances_m.size();
  if (distances_m.empty()) return s;
  std::sort(distances_m.begin(), distances_m.end());
  s.mean_m = std::accumulate(distances_m.begin(), distances_m.end(), 0.0) /
             static_cast<double>(s.count);
  s.median_m = Percentile(distances_m, 0.5);
  s.p90_m = Percentile(distances_m, 0.9);
  s.max_m = distances_m.back();
  // Voxel centres come from OctoMap's float coordinates, so a distance of exactly two voxel
  // edges may read 1e-7 m above it; the bound allows for that.
  const double bound_m = 2.0 * voxel_m * (1.0 + kFloatTolerance);
  const auto within = std::upper_bound(distances_m.begin(), distances_m.end(), bound_m);
  s.within_2_voxels =
      static_cast<double>(within - distances_m.begin()) / static_cast<double>(s.count);
  return s;
}

MapComparison CompareMaps(const std::vector<Eigen::Vector3d>& estimate_W,
                          const std::vector<Eigen::Vector3d>& reference_W, double voxel_m) {
  MapComparison c;
  c.estimate_error_m = NearestDistances(estimate_W, reference_W);
  c.reference_error_m = NearestDistances(reference_W, estimate_W);
  c.metrics.voxel_m = voxel_m;
  c.metrics.estimate_voxels = estimate_W.size();
  c.metrics.reference_voxels = reference_W.size();
  c.metrics.accuracy = SummarizeDistances(c.estimate_error_m, voxel_m);
  c.metrics.completeness = SummarizeDistances(c.reference_error_m, voxel_m);
  return c;
}

}  // namespace dve::mapping
