#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/dataset/dataset_reader.h"

namespace dve::dataset {

/// A colour + depth pair of PNG files, as EuRoC and TUM keep them, and where each is listed.
struct FramePaths {
  std::filesystem::path color, depth;
  std::string color_where, depth_where;  ///< "list:line", for messages
};

/// Reads a pair: colour as BGR (grey PNGs too), depth a 16-bit single-channel PNG at
/// `depth_units_per_metre`. Throws DatasetError naming the list line and the file.
RgbdFrame LoadFramePair(const FramePaths& paths, TimeNs t, const CameraIntrinsics& intrinsics,
                        double depth_units_per_metre);

}  // namespace dve::dataset
