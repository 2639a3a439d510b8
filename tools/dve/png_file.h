#pragma once

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

#include "sim/output/atomic_file.h"

namespace dve::cli {

/// Writes `image` as a PNG, whole or not at all (WriteFileAtomically); throws naming the path
/// when it cannot.
inline void WritePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) {
    throw std::runtime_error("cannot write '" + path.string() + "': PNG encoding failed");
  }
  const std::string_view bytes(reinterpret_cast<const char*>(png.data()), png.size());
  WriteFileAtomically(path, bytes);
}

}  // namespace dve::cli
