// TUM RGB-D layout, as the TUM benchmark ships it: rgb/ and depth/ PNGs named by their stamp in
// seconds, listed in rgb.txt and depth.txt; accelerometer.txt; groundtruth.txt (t x y z qx qy
// qz qw). Comment lines start with '#'.
#include "sim/dataset/dataset_files.h"
#include "sim/dataset/dataset_writer.h"
#include "sim/dataset/tum_layout.h"

namespace dve::dataset {
namespace {

std::string Columns(std::initializer_list<double> values) {
  std::string line;
  for (double v : values) line += " " + Exact(v);
  return line;
}

class TumWriter : public DatasetWriter {
 public:
  explicit TumWriter(const std::filesystem::path& dir)
      : dir_(dir),
        rgb_(dir / kTumRgbList),
        depth_(dir / kTumDepthList),
        accel_(dir / kTumAccelerometer),
        gyro_(dir / kTumGyroscope),
        truth_(dir / kTumGroundTruth) {
    rgb_.Line("# color images\n# timestamp filename");
    depth_.Line("# depth maps (16-bit PNG, 5000 units per metre, 0 = no depth; registered to "
                "the colour camera)\n# timestamp filename");
    accel_.Line("# accelerometer data: specific force in the IMU frame [m/s^2]\n"
                "# timestamp ax ay az");
    gyro_.Line("# gyroscope data (not part of TUM RGB-D): angular rate in the IMU frame "
               "[rad/s]\n# timestamp wx wy wz");
    truth_.Line("# ground truth trajectory of the body B\n# timestamp tx ty tz qx qy qz qw");
  }

  void AddImu(const ImuSample& s) override {
    const std::string t = StampSeconds(s.t);
    accel_.Line(t + Columns({s.f_I.x(), s.f_I.y(), s.f_I.z()}));
    gyro_.Line(t + Columns({s.w_WI_I.x(), s.w_WI_I.y(), s.w_WI_I.z()}));
  }

  void AddGroundTruth(const GroundTruthSample& g) override {
    truth_.Line(StampSeconds(g.t) + Columns({g.p_WB.x(), g.p_WB.y(), g.p_WB.z(), g.q_WB.x(),
                                             g.q_WB.y(), g.q_WB.z(), g.q_WB.w()}));
  }

  void AddFrame(const RgbdFrame& frame) override {
    const std::string t = StampSeconds(frame.t);
    const std::string rgb = "rgb/" + t + ".png", depth = "depth/" + t + ".png";
    WritePng(dir_ / rgb, frame.color);
    WritePng(dir_ / depth,
             DepthToUnits(frame.depth, kTumDepthUnitsPerMetre, (dir_ / depth).string()));
    rgb_.Line(t + " " + rgb);
    depth_.Line(t + " " + depth);
  }

  void Finish(const Calibration&) override {
    rgb_.Close();
    depth_.Close();
    accel_.Close();
    gyro_.Close();
    truth_.Close();
  }

 private:
  std::filesystem::path dir_;
  TextWriter rgb_, depth_, accel_, gyro_, truth_;
};

}  // namespace

std::unique_ptr<DatasetWriter> MakeTumWriter(const std::filesystem::path& dir) {
  return std::make_unique<TumWriter>(dir);
}

}  // namespace dve::dataset
