#include "sim/mapping/run_maps.h"

#include <algorithm>
#include <chrono>

#include "sim/mapping/map_figure.h"
#include "sim/mapping/map_files.h"

namespace dve::mapping {
namespace {

// How far above the highest camera position the figure still shows voxels [m]: walls and
// furniture at the flight's height stay, a ceiling goes.
constexpr double kFigureHeadroomM = 0.5;

}  // namespace

RunMaps::RunMaps(const MappingConfig& config)
    : estimate_(config.voxel_m, config.max_range_m),
      reference_(config.voxel_m, config.max_range_m),
      frame_step_(config.frame_step) {}

void RunMaps::Insert(const cv::Mat& depth_m, const cv::Mat& true_depth_m,
                     const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_WC_estimate,
                     const Eigen::Isometry3d& X_WC_true) {
  if (frames_offered_++ % frame_step_ != 0) return;
  const auto start = std::chrono::steady_clock::now();
  estimate_.InsertDepth(depth_m, intrinsics, X_WC_estimate);
  reference_.InsertDepth(true_depth_m, intrinsics, X_WC_true);
  max_camera_height_m_ = std::max(max_camera_height_m_, X_WC_true.translation().z());
  insert_wall_s_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

ScoredMaps RunMaps::Score() const {
  ScoredMaps maps;
  maps.estimate_W = estimate_.OccupiedCentres_W();
  maps.reference_W = reference_.OccupiedCentres_W();
  maps.comparison = CompareMaps(maps.estimate_W, maps.reference_W, estimate_.voxel_m());
  return maps;
}

void RunMaps::Write(const ScoredMaps& maps, const std::string& run_dir) const {
  const double voxel_m = estimate_.voxel_m();
  WriteErrorPly(run_dir + "/map_estimate.ply", maps.estimate_W,
                maps.comparison.estimate_error_m, voxel_m);
  WriteErrorPly(run_dir + "/map_reference.ply", maps.reference_W,
                maps.comparison.reference_error_m, voxel_m);
  estimate_.WriteBinary(run_dir + "/map_estimate.bt");
  reference_.WriteBinary(run_dir + "/map_reference.bt");
  DrawMapViews(maps.estimate_W, maps.comparison.estimate_error_m, voxel_m,
               max_camera_height_m_ + kFigureHeadroomM,
               "Estimated map (D435 depth at the estimated poses)",
               run_dir + "/map_estimate.png");
}

}  // namespace dve::mapping
