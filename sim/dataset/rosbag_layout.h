#pragma once

/// Topics and frame ids of a ROS 1 bag export, shared by its writer and reader.
namespace dve::dataset {

inline constexpr const char* kBagFile = "dataset.bag";
inline constexpr const char* kBagImageTopic = "/cam0/image_raw";        ///< sensor_msgs/Image rgb8
inline constexpr const char* kBagCameraInfoTopic = "/cam0/camera_info"; ///< sensor_msgs/CameraInfo
/// sensor_msgs/Image 16UC1 [mm], registered to cam0 (0 = no depth).
inline constexpr const char* kBagDepthTopic = "/depth0/image_raw";
inline constexpr const char* kBagImuTopic = "/imu0";                    ///< sensor_msgs/Imu
/// geometry_msgs/PoseStamped: the body B in the world W.
inline constexpr const char* kBagGroundTruthTopic = "/groundtruth/pose";

inline constexpr const char* kBagCameraFrame = "cam0";
inline constexpr const char* kBagImuFrame = "imu0";
inline constexpr const char* kBagWorldFrame = "world";

}  // namespace dve::dataset
