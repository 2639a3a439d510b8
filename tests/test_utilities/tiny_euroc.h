#pragma once

// A tiny EuRoC/ASL dataset written by hand, as a recorded one would come: 0.25 s of IMU at rest
// at 200 Hz, three 64 x 48 grey frames at 10 Hz with depth, ground truth at rest, and a Kalibr
// camchain. Tests corrupt copies of it to check `dve replay`'s errors without rendering.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace dve::testing {

inline constexpr int kTinyWidthPx = 64;
inline constexpr int kTinyHeightPx = 48;

/// Writes the dataset into `dir` (made anew) and returns it.
inline std::string WriteTinyEuroc(const std::string& dir) {
  namespace fs = std::filesystem;
  fs::remove_all(dir);
  const fs::path mav = fs::path(dir) / "mav0";
  for (const char* sensor : {"cam0/data", "depth0/data", "imu0", "state_groundtruth_estimate0"}) {
    fs::create_directories(mav / sensor);
  }
  constexpr long long kStart = 1'403'636'580'000'000'000;  // a EuRoC-like absolute clock
  std::ofstream imu(mav / "imu0/data.csv");
  std::ofstream gt(mav / "state_groundtruth_estimate0/data.csv");
  imu << "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
         "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]\n";
  gt << "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
        "q_RS_z [], v_x, v_y, v_z, bw_x, bw_y, bw_z, ba_x, ba_y, ba_z\n";
  for (int k = 0; k <= 50; ++k) {
    const long long t = kStart + k * 5'000'000LL;
    imu << t << ",0.001,-0.002,0.0005,0.01,-0.02,9.81\n";
    gt << t << ",1.0,2.0,1.5,1,0,0,0,0,0,0,0,0,0,0,0,0\n";
  }
  std::ofstream cam(mav / "cam0/data.csv"), depth(mav / "depth0/data.csv");
  cam << "#timestamp [ns],filename\n";
  depth << "#timestamp [ns],filename\n";
  for (int f = 0; f < 3; ++f) {
    const long long t = kStart + f * 100'000'000LL;
    const std::string name = std::to_string(t) + ".png";
    cv::Mat grey(kTinyHeightPx, kTinyWidthPx, CV_8UC1);
    for (int r = 0; r < grey.rows; ++r) {
      for (int c = 0; c < grey.cols; ++c) grey.at<std::uint8_t>(r, c) = ((r / 8 + c / 8) % 2) * 200;
    }
    cv::imwrite((mav / "cam0/data" / name).string(), grey);
    cv::imwrite((mav / "depth0/data" / name).string(),
                cv::Mat(kTinyHeightPx, kTinyWidthPx, CV_16UC1, cv::Scalar(2000)));
    cam << t << "," << name << "\n";
    depth << t << "," << name << "\n";
  }
  std::ofstream(fs::path(dir) / "kalibr_camchain.yaml")
      << "cam0:\n  T_cam_imu:\n  - [0.0, -1.0, 0.0, 0.0]\n  - [0.0, 0.0, -1.0, 0.0]\n"
         "  - [1.0, 0.0, 0.0, 0.0]\n  - [0.0, 0.0, 0.0, 1.0]\n  camera_model: pinhole\n"
         "  distortion_coeffs: [0.0, 0.0, 0.0, 0.0]\n  distortion_model: radtan\n"
         "  intrinsics: [60.0, 60.0, 31.5, 23.5]\n  resolution: [64, 48]\n"
         "  timeshift_cam_imu: 0.0\n";
  return dir;
}

/// Replaces line `line` (1-based, header included) of `path` with `text`, or removes it when
/// `text` is empty.
inline void ReplaceLine(const std::string& path, int line, const std::string& text) {
  std::ifstream in(path);
  std::string all, row;
  for (int n = 1; std::getline(in, row); ++n) {
    if (n == line) {
      if (!text.empty()) all += text + "\n";
    } else {
      all += row + "\n";
    }
  }
  std::ofstream(path) << all;
}

}  // namespace dve::testing
