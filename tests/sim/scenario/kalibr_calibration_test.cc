// Kalibr's camchain and IMU files: what is written reads back to the same numbers, and a bad
// file is refused with its line and key.
#include "sim/scenario/kalibr_calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "estimator/core/so3.h"

namespace dve {
namespace {

using ::testing::HasSubstr;

std::string Temporary(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(KalibrCalibrationTest, CamchainReadsBackExactly) {
  KalibrCamera camera;
  camera.intrinsics = {640, 480, 615.123456789, 614.9, 319.5, 239.25};
  camera.X_CI.linear() = so3::FromRollPitchYaw(-1.6, 0.01, -1.55).toRotationMatrix();
  camera.X_CI.translation() = Eigen::Vector3d(0.1, -0.0333333333333, 0.02);
  camera.timeshift_cam_imu_s = 0.0;
  const KalibrCamera back =
      ReadKalibrCamchain(Temporary("camchain.yaml", KalibrCamchainYaml(camera)));
  EXPECT_EQ(back.intrinsics.width_px, 640);
  EXPECT_EQ(back.intrinsics.fx, camera.intrinsics.fx);
  EXPECT_EQ(back.intrinsics.cy, camera.intrinsics.cy);
  EXPECT_TRUE(back.X_CI.matrix() == camera.X_CI.matrix());
  EXPECT_EQ(back.rostopic, "/cam0/image_raw");
}

TEST(KalibrCalibrationTest, ImuReadsBackExactly) {
  KalibrImu imu;
  imu.noise.gyro_noise_density = 6.11e-5;
  imu.noise.accel_bias_random_walk = 5.0e-5;
  imu.update_rate_hz = 200.0;
  const KalibrImu back = ReadKalibrImu(Temporary("imu.yaml", KalibrImuYaml(imu)));
  EXPECT_EQ(back.noise.gyro_noise_density, 6.11e-5);
  EXPECT_EQ(back.noise.accel_bias_random_walk, 5.0e-5);
  EXPECT_EQ(back.noise.accel_noise_density, imu.noise.accel_noise_density);
  EXPECT_EQ(back.update_rate_hz, 200.0);
}

TEST(KalibrCalibrationTest, BadFilesNameTheirLineAndKey) {
  const auto message = [](const std::string& name, const std::string& text) {
    try {
      ReadKalibrCamchain(Temporary(name, text));
    } catch (const CalibrationError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string rows = "  T_cam_imu:\n  - [1, 0, 0, 0]\n  - [0, 1, 0, 0]\n"
                           "  - [0, 0, 1, 0]\n  - [0, 0, 0, 1]\n";
  EXPECT_THAT(message("k1.yaml", "cam0:\n" + rows + "  camera_model: pinhole\n"
                                 "  resolution: [64, 48]\n"),
              HasSubstr("k1.yaml:2: cam0.intrinsics: missing"));
  EXPECT_THAT(message("k2.yaml", "cam0:\n" + rows + "  camera_model: pinhole\n"
                                 "  intrinsics: [60, 60, x, 23]\n  resolution: [64, 48]\n"),
              HasSubstr("k2.yaml:8: cam0.intrinsics: expected a number"));
  EXPECT_THAT(message("k3.yaml", "cam0:\n  T_cam_imu:\n  - [2, 0, 0, 0]\n  - [0, 1, 0, 0]\n"
                                 "  - [0, 0, 1, 0]\n  - [0, 0, 0, 1]\n"),
              HasSubstr("k3.yaml:3: cam0.T_cam_imu: not a rigid transform"));
  EXPECT_THAT(message("k4.yaml", "cam0:\n" + rows + "  camera_model: pinhole\n"
                                 "  distortion_coeffs: [0.1, 0, 0, 0]\n"
                                 "  intrinsics: [60, 60, 31.5, 23.5]\n  resolution: [64, 48]\n"),
              HasSubstr("cam0.distortion_coeffs: the estimator takes undistorted images"));
  EXPECT_THAT(message("k5.yaml", "imu0: {}\n"), HasSubstr("k5.yaml: no 'cam0' block"));
  EXPECT_THAT(message("k6.yaml", "cam0: [\n"), HasSubstr("k6.yaml:2: malformed YAML"));
  EXPECT_THAT(message("k_none.yaml", ""), HasSubstr("no 'cam0' block"));
}

}  // namespace
}  // namespace dve
