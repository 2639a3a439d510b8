#pragma once

#include <filesystem>
#include <memory>

#include "sim/dataset/dataset.h"

namespace dve::dataset {

/// Writes one sequence in one format into a folder (an export's staging folder). Samples come
/// in time order, stamped in the dataset clock; each format keeps what it can hold (TUM has no
/// ground-truth velocity or biases). Every write is checked and throws DatasetError naming the
/// file.
class DatasetWriter {
 public:
  virtual ~DatasetWriter() = default;
  virtual void AddImu(const ImuSample& sample) = 0;
  virtual void AddGroundTruth(const GroundTruthSample& sample) = 0;
  /// A colour frame (CV_8UC3, BGR) with its registered depth (CV_32FC1 [m]).
  virtual void AddFrame(const RgbdFrame& frame) = 0;
  /// Writes what the format keeps beside the data (EuRoC's sensor.yaml files, the bag's camera
  /// info) and closes every file.
  virtual void Finish(const Calibration& calibration) = 0;
};

/// EuRoC/ASL (mav0/cam0, mav0/depth0, mav0/imu0, mav0/state_groundtruth_estimate0).
std::unique_ptr<DatasetWriter> MakeEurocWriter(const std::filesystem::path& dir);
/// TUM RGB-D (rgb/, depth/, rgb.txt, depth.txt, accelerometer.txt, groundtruth.txt, and
/// gyroscope.txt, which TUM's Kinect did not have).
std::unique_ptr<DatasetWriter> MakeTumWriter(const std::filesystem::path& dir);
/// ROS 1 bag (dataset.bag).
std::unique_ptr<DatasetWriter> MakeRosbagWriter(const std::filesystem::path& dir);
std::unique_ptr<DatasetWriter> MakeWriter(Format format, const std::filesystem::path& dir);

}  // namespace dve::dataset
