// Reads a ROS 1 bag through Debian's rosbag_storage: sensor_msgs/Imu on /imu0, colour
// (rgb8, bgr8 or mono8) and 16UC1 depth [mm] images paired by their header stamps, and
// geometry_msgs/PoseStamped ground truth when present. Messages are ordered by header stamp.
#include <geometry_msgs/PoseStamped.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>

#include <map>
#include <opencv2/imgproc.hpp>

#include "sim/dataset/dataset_files.h"
#include "sim/dataset/dataset_reader.h"
#include "sim/dataset/rosbag_layout.h"

namespace dve::dataset {
namespace {

TimeNs Stamp(const ros::Time& t) { return static_cast<TimeNs>(t.toNSec()); }

class RosbagReader : public DatasetReader {
 public:
  explicit RosbagReader(const std::filesystem::path& path)
      : label_(path.filename().string()) {
    if (!std::filesystem::is_regular_file(path)) {
      throw DatasetError(path.string() + ": cannot open the bag (no such file)");
    }
    try {
      bag_.open(path.string(), rosbag::bagmode::Read);
    } catch (const std::exception& e) {
      throw DatasetError(path.string() + ": cannot open the bag: " + e.what());
    }
    std::map<TimeNs, Message> depth_at;
    std::map<TimeNs, Message> colour;
    std::map<std::string, long> count;
    TimeNs last_imu = 0, last_truth = 0;
    try {
      rosbag::View view(bag_);
      for (const rosbag::MessageInstance& m : view) {
        const std::string topic = m.getTopic();
        const std::string where = label_ + ": " + topic + " message " +
                                  std::to_string(++count[topic]);
        if (topic == kBagImuTopic) {
          const auto imu = m.instantiate<sensor_msgs::Imu>();
          if (!imu) throw DatasetError(where + ": not a sensor_msgs/Imu");
          ImuSample s;
          s.t = Stamp(imu->header.stamp);
          s.w_WI_I = {imu->angular_velocity.x, imu->angular_velocity.y, imu->angular_velocity.z};
          s.f_I = {imu->linear_acceleration.x, imu->linear_acceleration.y,
                   imu->linear_acceleration.z};
          ExpectFiniteImu(s, where);
          ExpectIncreasing(s.t, imu_.empty(), last_imu, where);
          imu_.push_back(s);
        } else if (topic == kBagGroundTruthTopic) {
          const auto pose = m.instantiate<geometry_msgs::PoseStamped>();
          if (!pose) throw DatasetError(where + ": not a geometry_msgs/PoseStamped");
          GroundTruthSample g;
          g.t = Stamp(pose->header.stamp);
          ExpectIncreasing(g.t, ground_truth_.empty(), last_truth, where);
          g.p_WB = {pose->pose.position.x, pose->pose.position.y, pose->pose.position.z};
          g.q_WB = Eigen::Quaterniond(pose->pose.orientation.w, pose->pose.orientation.x,
                                      pose->pose.orientation.y, pose->pose.orientation.z);
          if (!g.p_WB.allFinite() || std::abs(g.q_WB.norm() - 1.0) > 1e-6) {
            throw DatasetError(where + ": the pose is not finite or its quaternion not unit");
          }
          ground_truth_.push_back(g);
        } else if (topic == kBagImageTopic || topic == kBagDepthTopic) {
          const auto image = m.instantiate<sensor_msgs::Image>();
          if (!image) throw DatasetError(where + ": not a sensor_msgs/Image");
          const TimeNs t = Stamp(image->header.stamp);
          std::map<TimeNs, Message>& images = topic == kBagDepthTopic ? depth_at : colour;
          if (!images.emplace(t, Message{m, where}).second) {
            throw DatasetError(where + ": a second image at stamp " + std::to_string(t) + " ns");
          }
        }
      }
    } catch (const rosbag::BagException& e) {
      throw DatasetError(path.string() + ": cannot read the bag: " + e.what());
    }
    for (const auto& [t, message] : colour) {
      const auto depth = depth_at.find(t);
      if (depth == depth_at.end()) {
        throw DatasetError(message.where + ": no " + kBagDepthTopic + " image at its stamp " +
                           "(depth must be registered to the colour image)");
      }
      frames_.emplace_back(message, depth->second);
      frame_times_.push_back(t);
    }
    if (imu_.empty()) throw DatasetError(label_ + ": no " + kBagImuTopic + " messages");
  }

  RgbdFrame LoadFrame(std::size_t i, const CameraIntrinsics& intrinsics) override {
    const auto& [colour, depth] = frames_.at(i);
    RgbdFrame frame;
    frame.t = frame_times_.at(i);
    frame.intrinsics = intrinsics;
    std::string encoding;
    const cv::Mat colour_image = Decode(colour, intrinsics, {"rgb8", "bgr8", "mono8"}, &encoding);
    if (encoding == "rgb8") {
      cv::cvtColor(colour_image, frame.color, cv::COLOR_RGB2BGR);
    } else if (encoding == "mono8") {
      cv::cvtColor(colour_image, frame.color, cv::COLOR_GRAY2BGR);
    } else {
      frame.color = colour_image;
    }
    frame.depth =
        DepthFromUnits(Decode(depth, intrinsics, {"16UC1", "mono16"}, &encoding), 1000.0);
    return frame;
  }

 private:
  struct Message {
    rosbag::MessageInstance instance;
    std::string where;
  };

  static void ExpectIncreasing(TimeNs t, bool first, TimeNs& last, const std::string& where) {
    if (!first && t <= last) {
      throw DatasetError(where + ": timestamps must increase: " + std::to_string(t) +
                         " ns after " + std::to_string(last) + " ns");
    }
    last = t;
  }

  // The image as a cv::Mat over a copy of its data, after checking encoding, size and step.
  static cv::Mat Decode(const Message& m, const CameraIntrinsics& intrinsics,
                        std::initializer_list<const char*> encodings, std::string* encoding) {
    const auto image = m.instance.instantiate<sensor_msgs::Image>();
    *encoding = image->encoding;
    int type = -1;
    for (const char* e : encodings) {
      if (image->encoding == e) {
        type = image->encoding == "rgb8" || image->encoding == "bgr8"
                   ? CV_8UC3
                   : (image->encoding == "mono8" ? CV_8UC1 : CV_16UC1);
      }
    }
    if (type < 0) {
      std::string choices;
      for (const char* e : encodings) choices += std::string(choices.empty() ? "" : ", ") + e;
      throw DatasetError(m.where + ": encoding '" + image->encoding + "' (expected " + choices +
                         ")");
    }
    cv::Mat view(static_cast<int>(image->height), static_cast<int>(image->width), type);
    ExpectImageSize(view, intrinsics, m.where);
    const std::size_t row_bytes = view.cols * view.elemSize();
    if (image->is_bigendian || image->step < row_bytes ||
        image->data.size() < static_cast<std::size_t>(image->step) * image->height) {
      throw DatasetError(m.where + ": image data shorter than its size and step say (or big "
                         "endian)");
    }
    for (int r = 0; r < view.rows; ++r) {
      std::memcpy(view.ptr(r), &image->data[static_cast<std::size_t>(r) * image->step], row_bytes);
    }
    return view;
  }

  std::string label_;
  rosbag::Bag bag_;
  std::vector<std::pair<Message, Message>> frames_;
};

}  // namespace

std::unique_ptr<DatasetReader> OpenRosbag(const std::filesystem::path& path) {
  return std::make_unique<RosbagReader>(std::filesystem::is_directory(path) ? path / kBagFile
                                                                            : path);
}

std::unique_ptr<DatasetReader> OpenDataset(Format format, const std::filesystem::path& dir) {
  switch (format) {
    case Format::kEuroc: return OpenEuroc(dir);
    case Format::kTum: return OpenTum(dir);
    case Format::kRosbag: return OpenRosbag(dir);
  }
  throw DatasetError("unknown dataset format");
}

}  // namespace dve::dataset
