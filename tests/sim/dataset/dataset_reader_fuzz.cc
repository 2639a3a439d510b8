// Fuzz target of `dve replay`'s dataset readers (DVE_FUZZ_FORMAT: kEuroc or kTum, one target
// each). The input is written as every text file of a dataset folder (EuRoC's four data.csv,
// TUM's five lists); the reader either opens it or refuses it with a DatasetError. What opens
// must hold finite IMU samples, unit quaternions and increasing stamps, and its frames (whose
// images do not exist) must be refused the same way.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/dataset/dataset_reader.h"

namespace {

namespace fs = std::filesystem;
using dve::dataset::Format;

const fs::path& Folder() {
  static const fs::path dir = fs::temp_directory_path() /
                              ("dve_dataset_fuzz_" + std::to_string(getpid()));
  return dir;
}

void WriteEverywhere(Format format, const std::string& text) {
  const fs::path& dir = Folder();
  std::vector<fs::path> files;
  if (format == Format::kEuroc) {
    for (const char* sensor : {"cam0", "depth0", "imu0", "state_groundtruth_estimate0"}) {
      files.push_back(dir / "mav0" / sensor / "data.csv");
    }
  } else {
    for (const char* list : {"rgb.txt", "depth.txt", "accelerometer.txt", "gyroscope.txt",
                             "groundtruth.txt"}) {
      files.push_back(dir / list);
    }
  }
  for (const fs::path& file : files) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
  }
}

template <class Samples, class Time>
bool Increasing(const Samples& samples, Time time) {
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (time(samples[i]) <= time(samples[i - 1])) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr Format kFormat = Format::DVE_FUZZ_FORMAT;
  WriteEverywhere(kFormat, std::string(reinterpret_cast<const char*>(data), size));
  std::unique_ptr<dve::dataset::DatasetReader> reader;
  try {
    reader = dve::dataset::OpenDataset(kFormat, Folder());
  } catch (const dve::dataset::DatasetError&) {
    return 0;
  }
  for (const dve::ImuSample& s : reader->imu()) {
    if (!s.w_WI_I.allFinite() || !s.f_I.allFinite()) std::abort();
  }
  for (const dve::dataset::GroundTruthSample& g : reader->ground_truth()) {
    if (!g.p_WB.allFinite() || std::fabs(g.q_WB.norm() - 1.0) > 1e-6) std::abort();
  }
  if (!Increasing(reader->imu(), [](const auto& s) { return s.t; }) ||
      !Increasing(reader->ground_truth(), [](const auto& g) { return g.t; }) ||
      !Increasing(reader->frame_times(), [](dve::TimeNs t) { return t; })) {
    std::abort();
  }
  if (!reader->frame_times().empty()) {
    try {
      reader->LoadFrame(0, dve::CameraIntrinsics{});
    } catch (const dve::dataset::DatasetError&) {
      return 0;
    }
  }
  return 0;
}
