#include "sim/dataset/dataset.h"

#include "sim/dataset/dataset_writer.h"

namespace dve::dataset {

Format ParseFormat(const std::string& name) {
  if (name == "euroc") return Format::kEuroc;
  if (name == "tum") return Format::kTum;
  if (name == "rosbag") return Format::kRosbag;
  throw std::invalid_argument("unknown dataset format '" + name +
                              "' (choose euroc, tum or rosbag)");
}

const char* FormatName(Format format) {
  switch (format) {
    case Format::kEuroc: return "euroc";
    case Format::kTum: return "tum";
    case Format::kRosbag: return "rosbag";
  }
  return "?";
}

std::unique_ptr<DatasetWriter> MakeWriter(Format format, const std::filesystem::path& dir) {
  switch (format) {
    case Format::kEuroc: return MakeEurocWriter(dir);
    case Format::kTum: return MakeTumWriter(dir);
    case Format::kRosbag: return MakeRosbagWriter(dir);
  }
  throw DatasetError("unknown dataset format");
}

}  // namespace dve::dataset
