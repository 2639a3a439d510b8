// A ROS 1 bag through Debian's rosbag_storage: colour as sensor_msgs/Image rgb8 with its
// CameraInfo, depth as 16UC1 millimetres registered to the colour camera, sensor_msgs/Imu, and
// the ground truth as geometry_msgs/PoseStamped. Each message is recorded at its header stamp.
#include <geometry_msgs/PoseStamped.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>

#include <opencv2/imgproc.hpp>

#include "sim/dataset/dataset_files.h"
#include "sim/dataset/dataset_writer.h"
#include "sim/dataset/rosbag_layout.h"

namespace dve::dataset {
namespace {

ros::Time RosTime(TimeNs t) {
  ros::Time time;
  time.fromNSec(static_cast<std::uint64_t>(t));
  return time;
}

sensor_msgs::Image ImageMessage(const cv::Mat& image, const std::string& encoding,
                                int bytes_per_pixel, const std_msgs::Header& header) {
  sensor_msgs::Image m;
  m.header = header;
  m.height = static_cast<std::uint32_t>(image.rows);
  m.width = static_cast<std::uint32_t>(image.cols);
  m.encoding = encoding;
  m.is_bigendian = 0;
  m.step = static_cast<std::uint32_t>(image.cols * bytes_per_pixel);
  m.data.resize(static_cast<std::size_t>(m.step) * m.height);
  for (int r = 0; r < image.rows; ++r) {
    std::memcpy(&m.data[static_cast<std::size_t>(r) * m.step], image.ptr(r), m.step);
  }
  return m;
}

class RosbagWriter : public DatasetWriter {
 public:
  explicit RosbagWriter(const std::filesystem::path& dir) : path_(dir / kBagFile) {
    std::error_code ignored;
    std::filesystem::create_directories(dir, ignored);
    Checked([&] { bag_.open(path_.string(), rosbag::bagmode::Write); });
  }

  void AddImu(const ImuSample& s) override {
    sensor_msgs::Imu m;
    m.header.stamp = RosTime(s.t);
    m.header.seq = imu_seq_++;
    m.header.frame_id = kBagImuFrame;
    m.orientation_covariance[0] = -1.0;  // no orientation estimate (sensor_msgs/Imu's rule)
    m.angular_velocity.x = s.w_WI_I.x();
    m.angular_velocity.y = s.w_WI_I.y();
    m.angular_velocity.z = s.w_WI_I.z();
    m.linear_acceleration.x = s.f_I.x();
    m.linear_acceleration.y = s.f_I.y();
    m.linear_acceleration.z = s.f_I.z();
    Write(kBagImuTopic, m.header.stamp, m);
  }

  void AddGroundTruth(const GroundTruthSample& g) override {
    geometry_msgs::PoseStamped m;
    m.header.stamp = RosTime(g.t);
    m.header.seq = truth_seq_++;
    m.header.frame_id = kBagWorldFrame;
    m.pose.position.x = g.p_WB.x();
    m.pose.position.y = g.p_WB.y();
    m.pose.position.z = g.p_WB.z();
    m.pose.orientation.w = g.q_WB.w();
    m.pose.orientation.x = g.q_WB.x();
    m.pose.orientation.y = g.q_WB.y();
    m.pose.orientation.z = g.q_WB.z();
    Write(kBagGroundTruthTopic, m.header.stamp, m);
  }

  void AddFrame(const RgbdFrame& frame) override {
    std_msgs::Header header;
    header.stamp = RosTime(frame.t);
    header.seq = frame_seq_++;
    header.frame_id = kBagCameraFrame;
    cv::Mat rgb;
    cv::cvtColor(frame.color, rgb, cv::COLOR_BGR2RGB);
    Write(kBagImageTopic, header.stamp, ImageMessage(rgb, "rgb8", 3, header));
    const cv::Mat depth_mm = DepthToUnits(frame.depth, 1000.0, path_.string() + " " +
                                                                   kBagDepthTopic);
    Write(kBagDepthTopic, header.stamp, ImageMessage(depth_mm, "16UC1", 2, header));
    Write(kBagCameraInfoTopic, header.stamp, CameraInfo(frame.intrinsics, header));
  }

  void Finish(const Calibration&) override {
    Checked([&] { bag_.close(); });
  }

 private:
  static sensor_msgs::CameraInfo CameraInfo(const CameraIntrinsics& k,
                                            const std_msgs::Header& header) {
    sensor_msgs::CameraInfo m;
    m.header = header;
    m.width = static_cast<std::uint32_t>(k.width_px);
    m.height = static_cast<std::uint32_t>(k.height_px);
    m.distortion_model = "plumb_bob";
    m.D = {0.0, 0.0, 0.0, 0.0, 0.0};
    m.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
    m.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    m.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
    return m;
  }

  template <class Message>
  void Write(const char* topic, const ros::Time& stamp, const Message& m) {
    Checked([&] { bag_.write(topic, stamp, m); });
  }

  template <class Body>
  void Checked(Body body) {
    try {
      body();
    } catch (const std::exception& e) {
      throw DatasetError("cannot write '" + path_.string() + "': " + e.what());
    }
  }

  std::filesystem::path path_;
  rosbag::Bag bag_;
  std::uint32_t imu_seq_ = 0, truth_seq_ = 0, frame_seq_ = 0;
};

}  // namespace

std::unique_ptr<DatasetWriter> MakeRosbagWriter(const std::filesystem::path& dir) {
  return std::make_unique<RosbagWriter>(dir);
}

}  // namespace dve::dataset
