#include "sim/sensors/motion_blur.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>

namespace dve {
namespace {

constexpr std::uint8_t kDark = 40, kBright = 200;
constexpr int kSquarePx = 40;

// A checkerboard render (linear values kDark and kBright, squares of 40 px, the first corner
// at 20 px from the origin) on a fronto-parallel plane at depth z.
cv::Mat Checkerboard(const CameraIntrinsics& k) {
  cv::Mat image(k.height_px, k.width_px, CV_8UC3);
  for (int r = 0; r < k.height_px; ++r) {
    for (int c = 0; c < k.width_px; ++c) {
      const bool odd = (((c + 20) / kSquarePx) + ((r + 20) / kSquarePx)) % 2 == 1;
      image.at<cv::Vec3b>(r, c) = cv::Vec3b::all(odd ? kBright : kDark);
    }
  }
  return image;
}

// Where the profile, normalised to 0 (dark) .. 1 (bright), first crosses `level` going from
// `from` in steps of `step` (+1 or -1) [px, linear interpolation between pixels].
double Crossing(const std::vector<double>& profile, int from, int step, double level) {
  for (int i = from; i + step >= 0 && i + step < static_cast<int>(profile.size()); i += step) {
    const double a = profile[i], b = profile[i + step];
    if ((a - level) * (b - level) <= 0.0 && a != b) return i + step * (level - a) / (b - a);
  }
  return NAN;
}

// Width of the ramp of the edge near column `edge` in row `row` of channel 0 (10 % to 90 % of
// the step, divided by 0.8: the length of a linear ramp).
double EdgeWidth(const cv::Mat& image, int row, int edge) {
  std::vector<double> profile(image.cols);
  for (int c = 0; c < image.cols; ++c) {
    profile[c] = (image.at<cv::Vec3b>(row, c)[0] - double(kDark)) / (kBright - kDark);
  }
  // Rising or falling edge: walk from the left plateau to the right.
  const bool rising = profile[edge - 12] < 0.5;
  const double x10 = Crossing(profile, edge - 12, +1, rising ? 0.1 : 0.9);
  const double x90 = Crossing(profile, edge - 12, +1, rising ? 0.9 : 0.1);
  return (x90 - x10) / 0.8;
}

// The centre of that edge: where it crosses half-way.
double EdgeCentre(const cv::Mat& image, int row, int edge) {
  std::vector<double> profile(image.cols);
  for (int c = 0; c < image.cols; ++c) {
    profile[c] = (image.at<cv::Vec3b>(row, c)[0] - double(kDark)) / (kBright - kDark);
  }
  return Crossing(profile, edge - 12, +1, 0.5);
}

TEST(MotionBlurTest, MovingCheckerboardEdgesWidenByTheMotion) {
  const CameraIntrinsics k;  // 640 x 480, 615 px
  const cv::Mat render = Checkerboard(k);
  const cv::Mat depth(k.height_px, k.width_px, CV_32FC1, cv::Scalar(2.0f));
  const ShutterTiming global{0.03, 0.0};
  struct Case {
    CameraTwist twist;
    double speed_px_s;  // expected horizontal image speed at the image centre
  };
  // The case, 0.5 m/s sideways at 2 m with 30 ms (4.6 px); faster (9.2 px); a yaw of
  // 0.2 rad/s about the camera's y axis (-fx w_y = -123 px/s near the centre, 3.7 px).
  const std::vector<Case> cases = {
      {{Eigen::Vector3d(0.5, 0.0, 0.0), Eigen::Vector3d::Zero()}, -615.0 * 0.5 / 2.0},
      {{Eigen::Vector3d(-1.0, 0.0, 0.0), Eigen::Vector3d::Zero()}, 615.0 * 1.0 / 2.0},
      {{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.2, 0.0)}, -615.0 * 0.2}};
  for (const Case& c : cases) {
    cv::Mat out;
    IntegrateExposure(render, depth, k, c.twist, global, out);
    const double expected = std::fabs(c.speed_px_s) * global.exposure_s;
    // Vertical edges near the centre (columns 300 and 340) widen by the motion ...
    for (const int edge : {300, 340}) {
      for (const int row : {230, 250}) {
        EXPECT_NEAR(EdgeWidth(out, row, edge), expected, 1.0)
            << "edge " << edge << " row " << row << " expected " << expected;
        EXPECT_GT(EdgeWidth(out, row, edge), 2.0);  // not a sharp step
      }
    }
    std::printf("motion blur: expected %.2f px, measured %.2f px\n", expected,
                EdgeWidth(out, 230, 300));
    // ... and horizontal edges stay sharp: down a column, dark and bright meet between two
    // pixels.
    cv::Mat transposed = out.t();
    EXPECT_LE(EdgeWidth(transposed, 310, 220), 1.0 + 1e-9);  // a sharp step measures 1 px
  }
}

// The exposure by brute force: the mean of `samples` nearest-pixel samples (border pixels
// extended) along each pixel's path, in double precision.
cv::Mat BruteForceExposure(const cv::Mat& render, const cv::Mat& depth, const CameraIntrinsics& k,
                           const CameraTwist& twist, const ShutterTiming& timing, int samples) {
  cv::Mat out(render.size(), CV_8UC3);
  for (int r = 0; r < render.rows; ++r) {
    const double row_time = (r - 0.5 * (render.rows - 1)) * timing.row_readout_s;
    for (int c = 0; c < render.cols; ++c) {
      const Eigen::Vector2d flow = ImageVelocity(k, twist, c, r, depth.at<float>(r, c));
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int j = 0; j < samples; ++j) {
        const double s = row_time + timing.exposure_s * ((j + 0.5) / samples - 0.5);
        const int u = std::clamp(static_cast<int>(std::floor(c - flow.x() * s + 0.5)), 0,
                                 render.cols - 1);
        const int v = std::clamp(static_cast<int>(std::floor(r - flow.y() * s + 0.5)), 0,
                                 render.rows - 1);
        const cv::Vec3b p = render.at<cv::Vec3b>(v, u);
        sum += Eigen::Vector3d(p[0], p[1], p[2]);
      }
      for (int ch = 0; ch < 3; ++ch) {
        out.at<cv::Vec3b>(r, c)[ch] = static_cast<std::uint8_t>(std::lround(sum[ch] / samples));
      }
    }
  }
  return out;
}

TEST(MotionBlurTest, MatchesTheIntegralAlongEveryPath) {
  // A small camera, a textured render (smooth stripes in each channel) and two planes with an
  // edge between them and a few pixels with no return; a twist with every component and a
  // long exposure, so that paths run several pixels in every direction, across rows and out
  // of the image.
  CameraIntrinsics k;
  k.width_px = 64, k.height_px = 48, k.fx = k.fy = 61.5, k.cx = 31.5, k.cy = 23.5;
  cv::Mat render(k.height_px, k.width_px, CV_8UC3);
  cv::Mat depth(k.height_px, k.width_px, CV_32FC1);
  for (int r = 0; r < k.height_px; ++r) {
    for (int c = 0; c < k.width_px; ++c) {
      render.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<std::uint8_t>(128 + 100 * std::sin(0.5 * c)),
                                             static_cast<std::uint8_t>(128 + 100 * std::cos(0.4 * r)),
                                             static_cast<std::uint8_t>((7 * c + 11 * r) % 256));
      depth.at<float>(r, c) = (r * 7 + c * 3) % 97 == 0 ? 0.0f : (c < 30 ? 1.0f : 2.5f);
    }
  }
  const CameraTwist twist{Eigen::Vector3d(0.4, -0.3, 0.5), Eigen::Vector3d(0.3, -0.5, 0.8)};
  const ShutterTiming timing{0.2, 2e-3};
  cv::Mat out;
  IntegrateExposure(render, depth, k, twist, timing, out);
  const cv::Mat reference = BruteForceExposure(render, depth, k, twist, timing, 20000);
  // Paths at least half a pixel wide are integrated exactly: the reference's 20000 samples
  // leave it within 0.02 DN, so the two round alike or one apart. Narrower ones are sampled
  // once per row they cross, within half a pixel of the exact path.
  int wide = 0;
  for (int r = 0; r < k.height_px; ++r) {
    for (int c = 0; c < k.width_px; ++c) {
      const Eigen::Vector2d flow = ImageVelocity(k, twist, c, r, depth.at<float>(r, c));
      if (std::fabs(flow.x()) * timing.exposure_s < 0.55) continue;  // beside the float edge
      ++wide;
      for (int ch = 0; ch < 3; ++ch) {
        ASSERT_LE(std::abs(out.at<cv::Vec3b>(r, c)[ch] - reference.at<cv::Vec3b>(r, c)[ch]), 1)
            << "pixel (" << c << ", " << r << ") channel " << ch;
      }
    }
  }
  EXPECT_GT(wide, k.width_px * k.height_px / 2);
  // Every pixel, narrow paths included, on average within a fraction of a grey level.
  EXPECT_LT(cv::norm(out, reference, cv::NORM_L1) / (3.0 * out.total()), 1.0);
}

TEST(MotionBlurTest, RollingShutterShiftsEachRowByItsReadoutTime) {
  const CameraIntrinsics k;
  const cv::Mat render = Checkerboard(k);
  const cv::Mat depth(k.height_px, k.width_px, CV_32FC1, cv::Scalar(2.0f));
  const CameraTwist sideways{Eigen::Vector3d(0.5, 0.0, 0.0), Eigen::Vector3d::Zero()};
  const double speed_px_s = -615.0 * 0.5 / 2.0;
  const ShutterTiming rolling{0.0, 5e-5};  // no blur: only the row times
  cv::Mat out;
  IntegrateExposure(render, depth, k, sideways, rolling, out);
  // An edge at column 300 of the render: row r shows the scene at (r - 239.5) * 50 us, when the
  // edge was speed * that further along.
  for (const int row : {10, 100, 239, 380, 470}) {
    const double shift = speed_px_s * (row - 239.5) * rolling.row_readout_s;
    const double sharp_centre = EdgeCentre(render, row, 300);
    EXPECT_NEAR(EdgeCentre(out, row, 300) - sharp_centre, shift, 0.75) << "row " << row;
  }
  // The middle row is the frame's time: unchanged.
  EXPECT_EQ(cv::norm(out.row(240), render.row(240), cv::NORM_INF), 0.0);
}

TEST(MotionBlurTest, AtRestTheRenderIsUnchanged) {
  const CameraIntrinsics k;
  const cv::Mat render = Checkerboard(k);
  const cv::Mat depth(k.height_px, k.width_px, CV_32FC1, cv::Scalar(2.0f));
  cv::Mat out;
  IntegrateExposure(render, depth, k, CameraTwist{}, ShutterTiming{0.03, 5e-5}, out);
  EXPECT_EQ(cv::norm(out, render, cv::NORM_INF), 0.0);
}

TEST(MotionBlurTest, ImageVelocityIsTheDerivativeOfTheProjection) {
  const CameraIntrinsics k;
  const CameraTwist twist{Eigen::Vector3d(0.3, -0.2, 0.4), Eigen::Vector3d(0.1, -0.3, 0.25)};
  const double dt = 1e-6;
  // The camera moves by the twist for dt; a static point P (in the first camera frame C0) is
  // then at R^T (P - v dt) in the new frame, with R = Exp(w dt).
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(twist.w_WC_C.norm() * dt, twist.w_WC_C.normalized()).toRotationMatrix();
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.4, -0.3, 2.0), Eigen::Vector3d(-1.0, 0.5, 3.5),
                                   Eigen::Vector3d(0.0, 0.0, 1.0)}) {
    const Eigen::Vector2d before = k.Project(p);
    const Eigen::Vector2d after = k.Project(R.transpose() * (p - twist.v_WC_C * dt));
    const Eigen::Vector2d expected = (after - before) / dt;
    const Eigen::Vector2d flow = ImageVelocity(k, twist, before.x(), before.y(), p.z());
    EXPECT_NEAR((flow - expected).norm(), 0.0, 1e-3 * expected.norm()) << p.transpose();
  }
  // No return: as if infinitely far, only the rotation moves it.
  const CameraTwist translation{Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d::Zero()};
  EXPECT_EQ(ImageVelocity(k, translation, 100.0, 50.0, 0.0), Eigen::Vector2d::Zero());
}

TEST(MotionBlurTest, CameraTwistOnABodyAddsTheLeverArm) {
  // A body at the origin turning about its z axis at 1 rad/s, with a camera 0.2 m ahead looking
  // along the body's x axis (optical z = body x, optical x = -body y, optical y = -body z).
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translation() = Eigen::Vector3d(0.2, 0.0, 0.0);
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);
  R_WC.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
  R_WC.col(2) = Eigen::Vector3d(1.0, 0.0, 0.0);
  X_WC.linear() = R_WC;
  const CameraTwist twist =
      CameraTwistOnBody(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
                        Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 1.0), X_WC);
  // The camera moves at 0.2 m/s along world +y, which is optical -x; it turns about world z,
  // optical -y.
  EXPECT_NEAR((twist.v_WC_C - Eigen::Vector3d(-0.2, 0.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((twist.w_WC_C - Eigen::Vector3d(0.0, -1.0, 0.0)).norm(), 0.0, 1e-12);
}

TEST(MotionBlurTest, RejectsMismatchedImagesAndMotionThatIsNotFinite) {
  const CameraIntrinsics k;
  const cv::Mat render(480, 640, CV_8UC3, cv::Scalar::all(0));
  const cv::Mat depth(240, 320, CV_32FC1, cv::Scalar(1.0f));
  cv::Mat out;
  EXPECT_THROW(IntegrateExposure(render, depth, k, CameraTwist{}, ShutterTiming{}, out),
               std::invalid_argument);
  EXPECT_THROW(IntegrateExposure(cv::Mat(480, 640, CV_8UC1), cv::Mat(480, 640, CV_32FC1), k,
                                 CameraTwist{}, ShutterTiming{}, out),
               std::invalid_argument);
  const cv::Mat full_depth(480, 640, CV_32FC1, cv::Scalar(1.0f));
  const CameraTwist not_finite{Eigen::Vector3d(NAN, 0.0, 0.0), Eigen::Vector3d::Zero()};
  EXPECT_THROW(IntegrateExposure(render, full_depth, k, not_finite, ShutterTiming{}, out),
               std::invalid_argument);
  EXPECT_THROW(IntegrateExposure(render, full_depth, k, CameraTwist{}, ShutterTiming{INFINITY, 0.0},
                                 out),
               std::invalid_argument);
}

}  // namespace
}  // namespace dve
