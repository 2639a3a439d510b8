#pragma once

#include <cstdio>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>

#include "estimator/core/time.h"

/// The pieces every dataset writer and reader shares: checked text files, PNGs and depth in
/// integer units, stamps as text.
namespace dve::dataset {

/// A text file written line by line; every write is checked, and Close() (or the destructor,
/// which cannot report) closes it. Throws DatasetError "cannot write 'path': reason".
class TextWriter {
 public:
  explicit TextWriter(std::filesystem::path path);
  ~TextWriter();
  TextWriter(const TextWriter&) = delete;
  TextWriter& operator=(const TextWriter&) = delete;

  void Line(const std::string& line);
  void Close();

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

/// Writes `text` to `path` (in a staging folder: no rename needed). Throws DatasetError.
void WriteText(const std::filesystem::path& path, const std::string& text);
/// Writes an 8- or 16-bit image as PNG, its parent folder made. Throws DatasetError.
void WritePng(const std::filesystem::path& path, const cv::Mat& image);

/// CV_32FC1 depth [m] (0 = none) as CV_16UC1 in units of 1 / units_per_metre m, rounded.
/// Throws DatasetError naming `what` when a depth does not fit 16 bits.
cv::Mat DepthToUnits(const cv::Mat& depth_m, double units_per_metre, const std::string& what);
/// CV_16UC1 depth units back to CV_32FC1 metres, through whole millimetres where the units are
/// (dataset.h kMetresPerMillimetre), so an exported depth reads back as the float it was.
cv::Mat DepthFromUnits(const cv::Mat& units, double units_per_metre);

/// Seconds with nine decimals ("12.345000000"), exact for any stamp.
std::string StampSeconds(TimeNs t);
/// Double with enough digits to read back as the same value.
std::string Exact(double value);

}  // namespace dve::dataset
