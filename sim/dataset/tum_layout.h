#pragma once

/// File names of the TUM RGB-D layout, shared by its writer and reader. Stamps are seconds;
/// quaternions are x y z w; depth PNGs hold 5000 units per metre.
namespace dve::dataset {

inline constexpr const char* kTumRgbList = "rgb.txt";
inline constexpr const char* kTumDepthList = "depth.txt";
inline constexpr const char* kTumAccelerometer = "accelerometer.txt";
/// Not in TUM RGB-D (its Kinect had no gyroscope): the IMU's angular rate, for estimators
/// that need one. Same layout as accelerometer.txt.
inline constexpr const char* kTumGyroscope = "gyroscope.txt";
inline constexpr const char* kTumGroundTruth = "groundtruth.txt";

}  // namespace dve::dataset
