// Reads the EuRoC/ASL layout the way EuRoC loaders do: each data.csv by its rows (the header
// line is a '#' comment), nanosecond stamps, w-first quaternions. cam0 frames pair with the
// depth0 image of the same stamp.
#include <map>

#include "sim/dataset/euroc_layout.h"
#include "sim/dataset/file_frames.h"
#include "sim/dataset/text_table.h"

namespace dve::dataset {
namespace {

class EurocReader : public DatasetReader {
 public:
  explicit EurocReader(const std::filesystem::path& dir) {
    const std::filesystem::path mav = dir / kEurocRoot;
    const auto label = [](const char* sensor) {
      return std::string(kEurocRoot) + "/" + sensor + "/data.csv";
    };
    TableReader imu(mav / kEurocImu / "data.csv", label(kEurocImu), ',');
    while (imu.Next()) {
      imu.ExpectColumns(7);
      ImuSample s;
      s.t = imu.Nanoseconds(0);
      imu.ExpectIncreasing(s.t);
      s.w_WI_I = {imu.Real(1), imu.Real(2), imu.Real(3)};
      s.f_I = {imu.Real(4), imu.Real(5), imu.Real(6)};
      imu_.push_back(s);
    }

    const std::filesystem::path truth_csv = mav / kEurocGroundTruth / "data.csv";
    if (std::filesystem::exists(truth_csv)) {
      TableReader truth(truth_csv, label(kEurocGroundTruth), ',');
      while (truth.Next()) {
        truth.ExpectColumns(17);
        GroundTruthSample g;
        g.t = truth.Nanoseconds(0);
        truth.ExpectIncreasing(g.t);
        g.p_WB = {truth.Real(1), truth.Real(2), truth.Real(3)};
        g.q_WB = Eigen::Quaterniond(truth.Real(4), truth.Real(5), truth.Real(6), truth.Real(7));
        if (std::abs(g.q_WB.norm() - 1.0) > 1e-6) truth.Fail("the quaternion is not unit");
        g.v_WB_W = {truth.Real(8), truth.Real(9), truth.Real(10)};
        g.gyro_bias_I = {truth.Real(11), truth.Real(12), truth.Real(13)};
        g.accel_bias_I = {truth.Real(14), truth.Real(15), truth.Real(16)};
        ground_truth_.push_back(g);
      }
      ground_truth_has_velocity_ = true;
    }

    std::map<TimeNs, FramePaths> depth_at;
    TableReader depth(mav / kEurocDepth / "data.csv", label(kEurocDepth), ',');
    while (depth.Next()) {
      depth.ExpectColumns(2);
      const TimeNs t = depth.Nanoseconds(0);
      depth.ExpectIncreasing(t);
      FramePaths& p = depth_at[t];
      p.depth = mav / kEurocDepth / "data" / depth.Text(1);
      p.depth_where = depth.where();
    }
    TableReader cam(mav / kEurocCamera / "data.csv", label(kEurocCamera), ',');
    while (cam.Next()) {
      cam.ExpectColumns(2);
      const TimeNs t = cam.Nanoseconds(0);
      cam.ExpectIncreasing(t);
      const auto pair = depth_at.find(t);
      if (pair == depth_at.end()) {
        cam.Fail("no depth image at this stamp in " + label(kEurocDepth) +
                 " (depth is registered to cam0, one image per colour frame)");
      }
      FramePaths p = pair->second;
      p.color = mav / kEurocCamera / "data" / cam.Text(1);
      p.color_where = cam.where();
      frames_.push_back(p);
      frame_times_.push_back(t);
    }
  }

  RgbdFrame LoadFrame(std::size_t i, const CameraIntrinsics& intrinsics) override {
    return LoadFramePair(frames_.at(i), frame_times_.at(i), intrinsics, 1000.0);
  }

 private:
  std::vector<FramePaths> frames_;
};

}  // namespace

std::unique_ptr<DatasetReader> OpenEuroc(const std::filesystem::path& dir) {
  return std::make_unique<EurocReader>(dir);
}

}  // namespace dve::dataset
