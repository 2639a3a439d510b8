#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/dataset/dataset.h"

namespace dve::dataset {

/// A dataset opened for replay: its IMU samples and ground truth read and checked when it is
/// opened, its frames read one at a time. Stamps are in the dataset's clock. Every error is a
/// DatasetError that names the file and its line (or the bag's topic and message).
class DatasetReader {
 public:
  virtual ~DatasetReader() = default;

  const std::vector<ImuSample>& imu() const { return imu_; }
  /// Empty when the dataset has none.
  const std::vector<GroundTruthSample>& ground_truth() const { return ground_truth_; }
  /// EuRoC's ground truth holds the velocity; TUM's and the bag's poses do not.
  bool ground_truth_has_velocity() const { return ground_truth_has_velocity_; }
  const std::vector<TimeNs>& frame_times() const { return frame_times_; }

  /// Frame `i`: colour as BGR, depth in metres (0 = none), with `intrinsics`. Throws when an
  /// image cannot be read or is not intrinsics' size.
  virtual RgbdFrame LoadFrame(std::size_t i, const CameraIntrinsics& intrinsics) = 0;

 protected:
  std::vector<ImuSample> imu_;
  std::vector<GroundTruthSample> ground_truth_;
  bool ground_truth_has_velocity_ = false;
  std::vector<TimeNs> frame_times_;
};

/// Opens `dir` as `format`. Throws DatasetError.
std::unique_ptr<DatasetReader> OpenDataset(Format format, const std::filesystem::path& dir);
std::unique_ptr<DatasetReader> OpenEuroc(const std::filesystem::path& dir);
std::unique_ptr<DatasetReader> OpenTum(const std::filesystem::path& dir);
/// `path` is the bag, or a folder holding dataset.bag.
std::unique_ptr<DatasetReader> OpenRosbag(const std::filesystem::path& path);

/// Checks a decoded image against the calibration; `where` names it in the message.
void ExpectImageSize(const cv::Mat& image, const CameraIntrinsics& intrinsics,
                     const std::string& where);
/// Checks an IMU sample read from `where`: finite values.
void ExpectFiniteImu(const ImuSample& sample, const std::string& where);

}  // namespace dve::dataset
