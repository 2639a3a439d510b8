// Reads the TUM RGB-D layout: rgb.txt and depth.txt (stamp, file), each colour image paired with
// the depth image nearest in time within 0.02 s as TUM's associate.py does (an export's pairs
// share their stamps); accelerometer.txt and dve's gyroscope.txt, row by row on the same
// stamps; groundtruth.txt (t x y z qx qy qz qw) when present.
#include <map>

#include "sim/dataset/file_frames.h"
#include "sim/dataset/text_table.h"
#include "sim/dataset/tum_layout.h"

namespace dve::dataset {
namespace {

constexpr TimeNs kMaxPairGapNs = 20'000'000;  // associate.py's default max_difference

class TumReader : public DatasetReader {
 public:
  explicit TumReader(const std::filesystem::path& dir) {
    TableReader accel(dir / kTumAccelerometer, kTumAccelerometer, ' ');
    if (!std::filesystem::exists(dir / kTumGyroscope)) {
      throw DatasetError(std::string(kTumGyroscope) + ": cannot open the file: the estimator "
                         "needs angular rates, which TUM RGB-D does not have (dve's exports "
                         "write them beside accelerometer.txt)");
    }
    TableReader gyro(dir / kTumGyroscope, kTumGyroscope, ' ');
    while (accel.Next()) {
      accel.ExpectColumns(4);
      if (!gyro.Next()) accel.Fail(std::string("no row of ") + kTumGyroscope + " for this one");
      gyro.ExpectColumns(4);
      ImuSample s;
      s.t = accel.Seconds(0);
      accel.ExpectIncreasing(s.t);
      if (gyro.Seconds(0) != s.t) gyro.Fail(std::string("stamp differs from ") + accel.where());
      s.f_I = {accel.Real(1), accel.Real(2), accel.Real(3)};
      s.w_WI_I = {gyro.Real(1), gyro.Real(2), gyro.Real(3)};
      imu_.push_back(s);
    }
    if (gyro.Next()) gyro.Fail(std::string("more rows than ") + kTumAccelerometer);

    if (std::filesystem::exists(dir / kTumGroundTruth)) {
      TableReader truth(dir / kTumGroundTruth, kTumGroundTruth, ' ');
      while (truth.Next()) {
        truth.ExpectColumns(8);
        GroundTruthSample g;
        g.t = truth.Seconds(0);
        truth.ExpectIncreasing(g.t);
        g.p_WB = {truth.Real(1), truth.Real(2), truth.Real(3)};
        g.q_WB = Eigen::Quaterniond(truth.Real(7), truth.Real(4), truth.Real(5), truth.Real(6));
        if (std::abs(g.q_WB.norm() - 1.0) > 1e-6) truth.Fail("the quaternion is not unit");
        ground_truth_.push_back(g);
      }
    }

    std::map<TimeNs, FramePaths> depth_at;
    TableReader depth(dir / kTumDepthList, kTumDepthList, ' ');
    while (depth.Next()) {
      depth.ExpectColumns(2);
      const TimeNs t = depth.Seconds(0);
      depth.ExpectIncreasing(t);
      depth_at[t] = {{}, dir / depth.Text(1), {}, depth.where()};
    }
    TableReader rgb(dir / kTumRgbList, kTumRgbList, ' ');
    while (rgb.Next()) {
      rgb.ExpectColumns(2);
      const TimeNs t = rgb.Seconds(0);
      rgb.ExpectIncreasing(t);
      const FramePaths* nearest = Nearest(depth_at, t);
      if (nearest == nullptr) continue;  // no depth within 0.02 s: not an RGB-D frame
      FramePaths p = *nearest;
      p.color = dir / rgb.Text(1);
      p.color_where = rgb.where();
      frames_.push_back(p);
      frame_times_.push_back(t);
    }
  }

  RgbdFrame LoadFrame(std::size_t i, const CameraIntrinsics& intrinsics) override {
    return LoadFramePair(frames_.at(i), frame_times_.at(i), intrinsics, kTumDepthUnitsPerMetre);
  }

 private:
  static const FramePaths* Nearest(const std::map<TimeNs, FramePaths>& at, TimeNs t) {
    const FramePaths* best = nullptr;
    TimeNs best_gap = kMaxPairGapNs;
    auto it = at.lower_bound(t);
    for (int k = 0; k < 2; ++k) {
      if (it != at.end()) {
        const TimeNs gap = std::abs(it->first - t);
        if (gap < best_gap) {
          best_gap = gap;
          best = &it->second;
        }
      }
      if (it == at.begin()) break;
      --it;
    }
    return best;
  }

  std::vector<FramePaths> frames_;
};

}  // namespace

std::unique_ptr<DatasetReader> OpenTum(const std::filesystem::path& dir) {
  return std::make_unique<TumReader>(dir);
}

}  // namespace dve::dataset
