#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "estimator/core/time.h"

/// What the estimator consumes. The harness adapts its simulated sensors to these types, so the
/// estimator runs unchanged on recorded data.
///
/// Frames: I = IMU frame (rigid on the body); C = colour camera optical frame (OpenCV: x right,
/// y down, z forward). Depth is registered to C, so one set of intrinsics serves both images.
/// Timestamps: the sample instant for the IMU, mid-exposure for the camera.
namespace dve {

/// One IMU sample: what a strapdown IMU reports, noise and bias included.
struct ImuSample {
  TimeNs t = 0;                                   ///< sample time [ns]
  Eigen::Vector3d w_WI_I = Eigen::Vector3d::Zero();  ///< angular velocity of I in W, in I [rad/s]
  /// Specific force (acceleration of I in W minus gravity), in I [m/s^2]; at rest and level
  /// it reads (0, 0, +9.81).
  Eigen::Vector3d f_I = Eigen::Vector3d::Zero();
};

/// Pinhole intrinsics of an undistorted camera. Pixel centres are at integer coordinates:
/// pixel (u, v) covers [u - 0.5, u + 0.5) x [v - 0.5, v + 0.5).
struct CameraIntrinsics {
  int width_px = 640;   ///< image width [px]
  int height_px = 480;  ///< image height [px]
  double fx = 615.0;    ///< focal length along x [px]
  double fy = 615.0;    ///< focal length along y [px]
  double cx = 319.5;    ///< principal point x [px]
  double cy = 239.5;    ///< principal point y [px]

  /// Pixel [px] of a point p_CP in C [m]; requires p_CP.z() > 0.
  Eigen::Vector2d Project(const Eigen::Vector3d& p_CP) const {
    return {fx * p_CP.x() / p_CP.z() + cx, fy * p_CP.y() / p_CP.z() + cy};
  }

  /// Point in C [m] seen at pixel (u, v) [px] with planar depth z [m] along the optical axis.
  Eigen::Vector3d Unproject(double u, double v, double z) const {
    return {(u - cx) / fx * z, (v - cy) / fy * z, z};
  }
};

/// One registered colour + depth frame.
struct RgbdFrame {
  TimeNs t = 0;  ///< mid-exposure time [ns]
  /// Colour image, CV_8UC3 in OpenCV's BGR channel order (what cv::imwrite expects).
  cv::Mat color;
  /// Depth registered to the colour image, CV_32FC1: planar Z along C's optical axis [m];
  /// 0 marks a pixel with no valid return (out of range, hole, nothing hit).
  cv::Mat depth;
  CameraIntrinsics intrinsics;  ///< intrinsics of both images [px]
};

}  // namespace dve
