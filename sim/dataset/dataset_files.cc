#include "sim/dataset/dataset_files.h"

#include <opencv2/imgcodecs.hpp>

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstring>

#include "sim/dataset/dataset.h"

namespace dve::dataset {
namespace {

DatasetError CannotWrite(const std::filesystem::path& path, const std::string& reason) {
  return DatasetError("cannot write '" + path.string() + "': " + reason);
}

}  // namespace

TextWriter::TextWriter(std::filesystem::path path) : path_(std::move(path)) {
  std::error_code ignored;
  std::filesystem::create_directories(path_.parent_path(), ignored);
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) throw CannotWrite(path_, std::strerror(errno));
}

TextWriter::~TextWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void TextWriter::Line(const std::string& line) {
  if (std::fputs(line.c_str(), file_) < 0 || std::fputc('\n', file_) == EOF) {
    throw CannotWrite(path_, std::strerror(errno));
  }
}

void TextWriter::Close() {
  if (file_ == nullptr) return;
  const bool flushed = std::fflush(file_) == 0;
  const int flush_error = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) throw CannotWrite(path_, std::strerror(flushed ? errno : flush_error));
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  TextWriter file(path);
  if (!text.empty() && text.back() == '\n') {
    file.Line(text.substr(0, text.size() - 1));
  } else {
    file.Line(text);
  }
  file.Close();
}

void WritePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::error_code ignored;
  std::filesystem::create_directories(path.parent_path(), ignored);
  bool written = false;
  try {
    written = cv::imwrite(path.string(), image);
  } catch (const cv::Exception& e) {
    throw CannotWrite(path, e.what());
  }
  // OpenCV reports a failed write only as false; a full disk leaves a short file behind.
  if (!written) throw CannotWrite(path, "the PNG encoder failed (disk full?)");
}

cv::Mat DepthToUnits(const cv::Mat& depth_m, double units_per_metre, const std::string& what) {
  cv::Mat units(depth_m.size(), CV_16UC1);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* z = depth_m.ptr<float>(r);
    std::uint16_t* out = units.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      const double value = z[c] > 0.0f ? std::round(z[c] * units_per_metre) : 0.0;
      if (!(value <= 65535.0)) {
        throw DatasetError(what + ": depth " + std::to_string(z[c]) + " m does not fit 16 bits "
                           "at " + std::to_string(units_per_metre) + " units per metre");
      }
      out[c] = static_cast<std::uint16_t>(value);
    }
  }
  return units;
}

cv::Mat DepthFromUnits(const cv::Mat& units, double units_per_metre) {
  const double units_per_mm = units_per_metre / 1000.0;
  cv::Mat depth_m(units.size(), CV_32FC1);
  for (int r = 0; r < units.rows; ++r) {
    const std::uint16_t* in = units.ptr<std::uint16_t>(r);
    float* out = depth_m.ptr<float>(r);
    for (int c = 0; c < units.cols; ++c) {
      out[c] = static_cast<float>(in[c] / units_per_mm) * kMetresPerMillimetre;
    }
  }
  return depth_m;
}

std::string StampSeconds(TimeNs t) {
  char text[40];
  const TimeNs magnitude = t < 0 ? -t : t;
  std::snprintf(text, sizeof text, "%s%" PRId64 ".%09" PRId64, t < 0 ? "-" : "",
                magnitude / kNsPerSecond, magnitude % kNsPerSecond);
  return text;
}

std::string Exact(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace dve::dataset
