// EuRoC/ASL layout, as the EuRoC MAV datasets ship it: per sensor a folder under mav0/ with
// data.csv (nanosecond stamps) and sensor.yaml (T_BS, rate, intrinsics or noise); images as
// data/<stamp>.png. Quaternions are w-first.
#include <cinttypes>
#include <sstream>

#include "sim/dataset/dataset_files.h"
#include "sim/dataset/dataset_writer.h"
#include "sim/dataset/euroc_layout.h"

namespace dve::dataset {
namespace {

std::string Stamp(TimeNs t) { return std::to_string(t); }

std::string Csv(std::initializer_list<double> values) {
  std::string line;
  for (double v : values) line += "," + Exact(v);
  return line;
}

std::string MatrixYaml(const Eigen::Isometry3d& X) {
  const Eigen::Matrix4d M = X.matrix();
  std::ostringstream out;
  out << "T_BS:\n  cols: 4\n  rows: 4\n  data: [";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out << (r + c > 0 ? ", " : "") << Exact(M(r, c));
  }
  out << "]\n";
  return out.str();
}

std::string CameraSensorYaml(const std::string& comment, const Calibration& c) {
  const CameraIntrinsics& k = c.intrinsics;
  std::ostringstream out;
  out << "# General sensor definitions.\nsensor_type: camera\ncomment: " << comment << "\n\n"
      << "# Sensor extrinsics wrt. the body-frame.\n" << MatrixYaml(c.X_BC) << "\n"
      << "# Camera specific definitions.\nrate_hz: " << Exact(c.camera_hz) << "\n"
      << "resolution: [" << k.width_px << ", " << k.height_px << "]\n"
      << "camera_model: pinhole\n"
      << "intrinsics: [" << Exact(k.fx) << ", " << Exact(k.fy) << ", " << Exact(k.cx) << ", "
      << Exact(k.cy) << "] #fu, fv, cu, cv\n"
      << "distortion_model: radial-tangential\n"
      << "distortion_coefficients: [0.0, 0.0, 0.0, 0.0]\n";
  return out.str();
}

class EurocWriter : public DatasetWriter {
 public:
  explicit EurocWriter(const std::filesystem::path& dir)
      : mav_(dir / kEurocRoot),
        cam_(mav_ / kEurocCamera / "data.csv"),
        depth_(mav_ / kEurocDepth / "data.csv"),
        imu_(mav_ / kEurocImu / "data.csv"),
        truth_(mav_ / kEurocGroundTruth / "data.csv") {
    cam_.Line(kEurocImageHeader);
    depth_.Line(kEurocImageHeader);
    imu_.Line(kEurocImuHeader);
    truth_.Line(kEurocGroundTruthHeader);
  }

  void AddImu(const ImuSample& s) override {
    imu_.Line(Stamp(s.t) + Csv({s.w_WI_I.x(), s.w_WI_I.y(), s.w_WI_I.z(), s.f_I.x(), s.f_I.y(),
                                s.f_I.z()}));
  }

  void AddGroundTruth(const GroundTruthSample& g) override {
    truth_.Line(Stamp(g.t) +
                Csv({g.p_WB.x(), g.p_WB.y(), g.p_WB.z(), g.q_WB.w(), g.q_WB.x(), g.q_WB.y(),
                     g.q_WB.z(), g.v_WB_W.x(), g.v_WB_W.y(), g.v_WB_W.z(), g.gyro_bias_I.x(),
                     g.gyro_bias_I.y(), g.gyro_bias_I.z(), g.accel_bias_I.x(),
                     g.accel_bias_I.y(), g.accel_bias_I.z()}));
  }

  void AddFrame(const RgbdFrame& frame) override {
    const std::string name = Stamp(frame.t) + ".png";
    const std::filesystem::path depth_png = mav_ / kEurocDepth / "data" / name;
    WritePng(mav_ / kEurocCamera / "data" / name, frame.color);
    WritePng(depth_png, DepthToUnits(frame.depth, 1000.0, depth_png.string()));
    cam_.Line(Stamp(frame.t) + "," + name);
    depth_.Line(Stamp(frame.t) + "," + name);
  }

  void Finish(const Calibration& c) override {
    cam_.Close();
    depth_.Close();
    imu_.Close();
    truth_.Close();
    WriteText(mav_ / kEurocCamera / "sensor.yaml",
              CameraSensorYaml("simulated D435 colour camera (after the low-light model)", c));
    WriteText(mav_ / kEurocDepth / "sensor.yaml",
              CameraSensorYaml("simulated D435 depth, registered to cam0: 16-bit PNG in mm, "
                               "0 = no depth",
                               c));
    std::ostringstream imu;
    imu << "# General sensor definitions.\nsensor_type: imu\n"
        << "comment: simulated VN-100-class IMU\n\n"
        << "# Sensor extrinsics wrt. the body-frame.\n" << MatrixYaml(c.X_BI) << "\n"
        << "rate_hz: " << Exact(c.imu_hz) << "\n\n"
        << "# inertial sensor noise model parameters (static)\n"
        << "gyroscope_noise_density: " << Exact(c.imu.gyro_noise_density)
        << "     # [ rad / s / sqrt(Hz) ]   ( gyro \"white noise\" )\n"
        << "gyroscope_random_walk: " << Exact(c.imu.gyro_bias_random_walk)
        << "       # [ rad / s^2 / sqrt(Hz) ] ( gyro bias diffusion )\n"
        << "accelerometer_noise_density: " << Exact(c.imu.accel_noise_density)
        << "  # [ m / s^2 / sqrt(Hz) ]   ( accel \"white noise\" )\n"
        << "accelerometer_random_walk: " << Exact(c.imu.accel_bias_random_walk)
        << "    # [ m / s^3 / sqrt(Hz) ]   ( accel bias diffusion )\n";
    WriteText(mav_ / kEurocImu / "sensor.yaml", imu.str());
    WriteText(mav_ / kEurocGroundTruth / "sensor.yaml",
              "# General sensor definitions.\nsensor_type: visual-inertial\n"
              "comment: simulator ground truth of the body B\n\n" +
                  MatrixYaml(Eigen::Isometry3d::Identity()));
  }

 private:
  std::filesystem::path mav_;
  TextWriter cam_, depth_, imu_, truth_;
};

}  // namespace

std::unique_ptr<DatasetWriter> MakeEurocWriter(const std::filesystem::path& dir) {
  return std::make_unique<EurocWriter>(dir);
}

}  // namespace dve::dataset
