#pragma once

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "estimator/core/measurements.h"
#include "sim/scenario/imu_config.h"

/// Kalibr's calibration files, as OpenVINS and ORB-SLAM3 read them: the camera chain
/// (kalibr_camchain.yaml) and the IMU noise (kalibr_imu.yaml). Written for every dataset
/// export, read by `dve replay`.
namespace dve {

/// Kalibr's cam0: a pinhole camera without distortion, and its pose against the IMU.
struct KalibrCamera {
  CameraIntrinsics intrinsics;                               ///< fu fv cu cv, resolution [px]
  Eigen::Isometry3d X_CI = Eigen::Isometry3d::Identity();    ///< T_cam_imu: I in C [m]
  double timeshift_cam_imu_s = 0.0;  ///< t_imu = t_cam + shift [s]
  std::string rostopic = "/cam0/image_raw";
};

/// Kalibr's imu0: continuous-time noise densities and random walks (Kalibr's model, the
/// units of sensors.imu) and the rate.
struct KalibrImu {
  ImuConfig noise;
  double update_rate_hz = 200.0;
  std::string rostopic = "/imu0";
};

/// A calibration file that cannot be used; the message names the file and, where one is to
/// blame, the line and key.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string KalibrCamchainYaml(const KalibrCamera& camera);
std::string KalibrImuYaml(const KalibrImu& imu);

/// Reads cam0 of a camchain file. Throws CalibrationError ("file:line: cam0.key: problem").
KalibrCamera ReadKalibrCamchain(const std::string& path);
/// Reads imu0 of an IMU file. Throws CalibrationError.
KalibrImu ReadKalibrImu(const std::string& path);

}  // namespace dve
