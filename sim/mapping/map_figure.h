#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dve::mapping {

/// The paper's map figure for one map: a top view and an oblique view of its voxel centres in
/// W [m], coloured by height (top row) and by error (bottom row, 0 to 4 voxel edges). Voxels
/// above max_height_m are left out, so that a ceiling does not hide the room from above. One
/// PNG through gnuplot (sim/eval/gnuplot.h), of at most 15 000 of the voxels (every n-th),
/// written atomically; throws std::runtime_error.
void DrawMapViews(const std::vector<Eigen::Vector3d>& points_W,
                  const std::vector<double>& error_m, double voxel_m, double max_height_m,
                  const std::string& title, const std::string& png_path);

}  // namespace dve::mapping
