#include "sim/dataset/exact_depth.h"

#include <cinttypes>
#include <cstdio>

#include "sim/dataset/dataset.h"
#include "sim/dataset/dataset_files.h"
#include "sim/dataset/text_table.h"

namespace dve::dataset {

std::vector<ExactDepth> DepthsNotHeldByUnits(const cv::Mat& depth_m, double units_per_metre) {
  const cv::Mat back =
      DepthFromUnits(DepthToUnits(depth_m, units_per_metre, kExactDepthFile), units_per_metre);
  std::vector<ExactDepth> exact;
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* z = depth_m.ptr<float>(r);
    const float* read = back.ptr<float>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      if (z[c] != read[c]) exact.push_back({r, c, z[c]});
    }
  }
  return exact;
}

std::string ExactDepthRow(TimeNs t, const ExactDepth& d) {
  char row[96];
  std::snprintf(row, sizeof row, "%" PRId64 ",%d,%d,%.9g", t, d.row, d.col, d.depth_m);
  return row;
}

std::map<TimeNs, std::vector<ExactDepth>> ReadExactDepths(const std::filesystem::path& dir) {
  std::map<TimeNs, std::vector<ExactDepth>> by_frame;
  if (!std::filesystem::exists(dir / kExactDepthFile)) return by_frame;
  TableReader table(dir / kExactDepthFile, kExactDepthFile, ',');
  while (table.Next()) {
    table.ExpectColumns(4);
    const double row = table.Real(1), col = table.Real(2);
    if (row < 0 || col < 0 || row > 1e5 || col > 1e5 || row != static_cast<int>(row) ||
        col != static_cast<int>(col)) {
      table.Fail("row and column must be whole pixel indices");
    }
    by_frame[table.Nanoseconds(0)].push_back(
        {static_cast<int>(row), static_cast<int>(col), static_cast<float>(table.Real(3))});
  }
  return by_frame;
}

void RestoreExactDepths(const std::vector<ExactDepth>& depths, cv::Mat& depth_m) {
  for (const ExactDepth& d : depths) {
    if (d.row >= depth_m.rows || d.col >= depth_m.cols) {
      throw DatasetError(std::string(kExactDepthFile) + ": pixel (" + std::to_string(d.row) +
                         ", " + std::to_string(d.col) + ") outside the depth image");
    }
    depth_m.at<float>(d.row, d.col) = d.depth_m;
  }
}

}  // namespace dve::dataset
