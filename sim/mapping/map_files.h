#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dve::mapping {

/// Distances at and beyond this many voxel edges get the last colour of the PLY scale, so a
/// colour means the same error in every run of one voxel size.
constexpr double kErrorColourFullScaleVoxels = 4.0;

/// Writes voxel centres in W [m] as a binary little-endian PLY point cloud that MeshLab and
/// CloudCompare open: float x y z [m], uchar red green blue (the error on OpenCV's turbo scale,
/// blue at 0 to red at kErrorColourFullScaleVoxels voxels) and float error [m] (a scalar field;
/// non-finite errors are stored as -1). Written through a temporary name and a rename. Throws
/// std::invalid_argument when the sizes differ, std::runtime_error when it cannot write.
void WriteErrorPly(const std::string& path, const std::vector<Eigen::Vector3d>& points_W,
                   const std::vector<double>& error_m, double voxel_m);

}  // namespace dve::mapping
