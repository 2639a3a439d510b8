#pragma once

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "estimator/core/measurements.h"
#include "sim/scenario/imu_config.h"

/// What a dataset holds, in the formats other estimators read (EuRoC/ASL, TUM RGB-D, ROS 1
/// bag): the IMU samples, the registered colour + depth frames and the ground truth of B.
namespace dve::dataset {

enum class Format { kEuroc, kTum, kRosbag };

/// "euroc", "tum" or "rosbag"; throws std::invalid_argument naming the choices.
Format ParseFormat(const std::string& name);
const char* FormatName(Format format);

/// Dataset stamps are simulation time plus this offset [ns]: a ROS bag cannot hold time 0,
/// and one sequence keeps one clock in every format. dve_export.json records it.
constexpr TimeNs kExportTimeOffsetNs = 1'000'000'000;

/// Ground truth of the body B at one instant (EuRoC's state_groundtruth_estimate0).
struct GroundTruthSample {
  TimeNs t = 0;                                              ///< dataset clock [ns]
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();            ///< [m]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< Hamilton
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();          ///< [m/s]
  Eigen::Vector3d gyro_bias_I = Eigen::Vector3d::Zero();     ///< true gyro bias [rad/s]
  Eigen::Vector3d accel_bias_I = Eigen::Vector3d::Zero();    ///< true accel bias [m/s^2]
};

/// The sensor rig of a dataset: one colour camera C with depth registered to it, one IMU I,
/// both on the body B whose ground truth the dataset holds.
struct Calibration {
  CameraIntrinsics intrinsics;                            ///< of colour and depth [px]
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity(); ///< C in B [m]
  Eigen::Isometry3d X_BI = Eigen::Isometry3d::Identity(); ///< I in B [m]
  ImuConfig imu;                                          ///< noise densities and random walks
  double imu_hz = 200.0;
  double camera_hz = 10.0;
};

/// Depth images hold millimetres (EuRoC, bag: 1 mm per unit; TUM: 5000 units per metre). The
/// D435 model rounds depth to 1 mm in float (sensors.depth.depth_unit_m), so a depth read back
/// through its millimetres is the float the estimator received.
constexpr float kMetresPerMillimetre = 0.001f;
constexpr double kTumDepthUnitsPerMetre = 5000.0;

/// A dataset that cannot be read or written as asked; the message names the file and, where
/// one is to blame, its line.
class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dve::dataset
