#include "sim/scenario/kalibr_calibration.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace dve {
namespace {

// Shortest text that reads back as the same double.
std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string Row(std::initializer_list<double> values) {
  std::string row = "[";
  for (double v : values) row += (row.size() > 1 ? ", " : "") + Number(v);
  return row + "]";
}

// Reads the keys of one sensor block of a Kalibr file, each error with its file and line.
class Block {
 public:
  Block(const std::string& path, const std::string& name) : path_(path), name_(name) {
    YAML::Node root;
    try {
      root = YAML::LoadFile(path);
    } catch (const YAML::BadFile&) {
      throw CalibrationError(path + ": cannot open the calibration file");
    } catch (const YAML::ParserException& e) {
      throw CalibrationError(path + ":" + std::to_string(e.mark.line + 1) +
                             ": malformed YAML: " + e.msg);
    }
    if (!root.IsMap() || !root[name]) {
      throw CalibrationError(path + ": no '" + name + "' block (is it a Kalibr " +
                             (name == "cam0" ? "camchain" : "IMU") + " file?)");
    }
    node_ = root[name];
  }

  YAML::Node Key(const std::string& key) const {
    const YAML::Node value = node_[key];
    if (!value) Fail(node_, key, "missing");
    return value;
  }
  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  double Real(const YAML::Node& node, const std::string& key) const {
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(node, key, "expected a number");
    }
    if (!std::isfinite(value)) Fail(node, key, "not a finite number");
    return value;
  }
  double Real(const std::string& key) const { return Real(Key(key), key); }

  std::vector<double> Reals(const YAML::Node& node, const std::string& key,
                            std::size_t count) const {
    if (!node.IsSequence() || node.size() != count) {
      Fail(node, key, "expected a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> values;
    for (const YAML::Node& item : node) values.push_back(Real(item, key));
    return values;
  }
  std::vector<double> Reals(const std::string& key, std::size_t count) const {
    return Reals(Key(key), key, count);
  }

  std::string Text(const std::string& key) const {
    try {
      return Key(key).as<std::string>();
    } catch (const YAML::Exception&) {
      Fail(Key(key), key, "expected a string");
    }
  }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& problem) const {
    const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : node_.Mark().line + 1;
    throw CalibrationError(path_ + ":" + std::to_string(line) + ": " + name_ + "." + key + ": " +
                           problem);
  }

 private:
  std::string path_;
  std::string name_;
  YAML::Node node_;
};

}  // namespace

std::string KalibrCamchainYaml(const KalibrCamera& camera) {
  const CameraIntrinsics& k = camera.intrinsics;
  const Eigen::Matrix4d T = camera.X_CI.matrix();
  std::ostringstream out;
  out << "# Kalibr camera chain: cam0 is the colour camera (OpenCV optical frame); the depth\n"
         "# images are registered to it. T_cam_imu maps points from the IMU frame to cam0.\n"
         "cam0:\n"
         "  T_cam_imu:\n";
  for (int r = 0; r < 4; ++r) {
    out << "  - " << Row({T(r, 0), T(r, 1), T(r, 2), T(r, 3)}) << "\n";
  }
  out << "  cam_overlaps: []\n"
         "  camera_model: pinhole\n"
         "  # no distortion: the simulated camera is an ideal pinhole\n"
         "  distortion_coeffs: [0.0, 0.0, 0.0, 0.0]\n"
         "  distortion_model: radtan\n"
      << "  intrinsics: " << Row({k.fx, k.fy, k.cx, k.cy}) << "\n"
      << "  resolution: [" << k.width_px << ", " << k.height_px << "]\n"
      << "  rostopic: " << camera.rostopic << "\n"
      << "  timeshift_cam_imu: " << Number(camera.timeshift_cam_imu_s) << "\n";
  return out.str();
}

std::string KalibrImuYaml(const KalibrImu& imu) {
  std::ostringstream out;
  out << "# Kalibr IMU noise model: the simulated IMU's white noise and bias random walk.\n"
         "imu0:\n"
         "  T_i_b:\n"
         "  - [1.0, 0.0, 0.0, 0.0]\n"
         "  - [0.0, 1.0, 0.0, 0.0]\n"
         "  - [0.0, 0.0, 1.0, 0.0]\n"
         "  - [0.0, 0.0, 0.0, 1.0]\n"
      << "  accelerometer_noise_density: " << Number(imu.noise.accel_noise_density)
      << "  # [m/s^2/sqrt(Hz)]\n"
      << "  accelerometer_random_walk: " << Number(imu.noise.accel_bias_random_walk)
      << "  # [m/s^3/sqrt(Hz)]\n"
      << "  gyroscope_noise_density: " << Number(imu.noise.gyro_noise_density)
      << "  # [rad/s/sqrt(Hz)]\n"
      << "  gyroscope_random_walk: " << Number(imu.noise.gyro_bias_random_walk)
      << "  # [rad/s^2/sqrt(Hz)]\n"
      << "  model: calibrated\n"
      << "  rostopic: " << imu.rostopic << "\n"
      << "  time_offset: 0.0\n"
      << "  update_rate: " << Number(imu.update_rate_hz) << "\n";
  return out.str();
}

KalibrCamera ReadKalibrCamchain(const std::string& path) {
  const Block cam(path, "cam0");
  KalibrCamera camera;
  const YAML::Node T = cam.Key("T_cam_imu");
  if (!T.IsSequence() || T.size() != 4) cam.Fail(T, "T_cam_imu", "expected 4 rows of 4 numbers");
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    const std::vector<double> row = cam.Reals(T[r], "T_cam_imu", 4);
    for (int c = 0; c < 4; ++c) M(r, c) = row[c];
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  // A rotation to the precision a file holds: orthonormal and right-handed.
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0 ||
      (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-12) {
    cam.Fail(T, "T_cam_imu", "not a rigid transform (rotation not orthonormal, or last row not "
                             "0 0 0 1)");
  }
  camera.X_CI.linear() = R;
  camera.X_CI.translation() = M.topRightCorner<3, 1>();
  if (cam.Text("camera_model") != "pinhole") {
    cam.Fail(cam.Key("camera_model"), "camera_model", "only 'pinhole' is supported");
  }
  if (cam.Has("distortion_coeffs")) {
    for (double d : cam.Reals(cam.Key("distortion_coeffs"), "distortion_coeffs",
                              cam.Key("distortion_coeffs").size())) {
      if (d != 0.0) {
        cam.Fail(cam.Key("distortion_coeffs"), "distortion_coeffs",
                 "the estimator takes undistorted images: rectify them first");
      }
    }
  }
  const std::vector<double> k = cam.Reals("intrinsics", 4);
  const std::vector<double> size = cam.Reals("resolution", 2);
  for (double s : size) {
    if (s < 1.0 || s > 16384.0 || s != std::floor(s)) {
      cam.Fail(cam.Key("resolution"), "resolution", "expected two whole numbers of pixels");
    }
  }
  if (k[0] <= 0.0 || k[1] <= 0.0) cam.Fail(cam.Key("intrinsics"), "intrinsics", "fu, fv must be > 0");
  camera.intrinsics = {static_cast<int>(size[0]), static_cast<int>(size[1]), k[0], k[1], k[2], k[3]};
  if (cam.Has("timeshift_cam_imu")) camera.timeshift_cam_imu_s = cam.Real("timeshift_cam_imu");
  if (cam.Has("rostopic")) camera.rostopic = cam.Text("rostopic");
  return camera;
}

KalibrImu ReadKalibrImu(const std::string& path) {
  const Block imu_block(path, "imu0");
  KalibrImu imu;
  const auto density = [&](const std::string& key) {
    const double value = imu_block.Real(key);
    if (value < 0.0) imu_block.Fail(imu_block.Key(key), key, "must be >= 0");
    return value;
  };
  imu.noise.accel_noise_density = density("accelerometer_noise_density");
  imu.noise.accel_bias_random_walk = density("accelerometer_random_walk");
  imu.noise.gyro_noise_density = density("gyroscope_noise_density");
  imu.noise.gyro_bias_random_walk = density("gyroscope_random_walk");
  imu.update_rate_hz = imu_block.Real("update_rate");
  if (imu.update_rate_hz <= 0.0) {
    imu_block.Fail(imu_block.Key("update_rate"), "update_rate", "must be > 0");
  }
  if (imu_block.Has("rostopic")) imu.rostopic = imu_block.Text("rostopic");
  return imu;
}

}  // namespace dve
