#pragma once

#include <filesystem>
#include <map>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "estimator/core/time.h"

namespace dve::dataset {

/// An export's record of the depths that its 16-bit images cannot hold exactly, so that a
/// replay gives the estimator the floats the run gave it. The D435 model rounds a depth to
/// 1 mm in float for most pixels but in double for its flying pixels, and the two floats of
/// one millimetre differ in their last bit; a dataset of millimetres keeps one of them.
/// One row per such pixel: "t_ns,row,col,depth_m" (the float, exact in 9 digits).
inline constexpr const char* kExactDepthFile = "dve_exact_depth.csv";

struct ExactDepth {
  int row = 0, col = 0;
  float depth_m = 0.0f;
};

/// The pixels of `depth_m` (CV_32FC1 [m]) that do not read back exactly from
/// `units_per_metre` (dataset_files.h DepthToUnits / DepthFromUnits).
std::vector<ExactDepth> DepthsNotHeldByUnits(const cv::Mat& depth_m, double units_per_metre);
std::string ExactDepthRow(TimeNs t, const ExactDepth& d);

/// Reads kExactDepthFile of `dir` by frame stamp (dataset clock); empty when there is none.
/// Throws DatasetError naming the line.
std::map<TimeNs, std::vector<ExactDepth>> ReadExactDepths(const std::filesystem::path& dir);
/// Puts `depths` into `depth_m`; throws DatasetError when one lies outside it.
void RestoreExactDepths(const std::vector<ExactDepth>& depths, cv::Mat& depth_m);

}  // namespace dve::dataset
