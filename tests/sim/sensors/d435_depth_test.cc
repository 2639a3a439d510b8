#include "sim/sensors/d435_depth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include <opencv2/core.hpp>

namespace dve {
namespace {

// The D435 depth intrinsics at 640x480 measured on one unit (research notes, section 4.1).
CameraIntrinsics D435At640x480() {
  CameraIntrinsics k;
  k.fx = k.fy = 384.21;
  k.cx = 319.5;
  k.cy = 239.5;
  return k;
}

cv::Mat Plane(double z) { return cv::Mat(480, 640, CV_32FC1, cv::Scalar(z)); }

int CountFate(const cv::Mat& fate, DepthPixelFate which) {
  return cv::countNonZero(fate == static_cast<int>(which));
}

TEST(D435DepthTest, StandardDeviationOnAPlaneMatchesSigmaZ) {
  const D435DepthModel model(DepthNoiseConfig{});
  const CameraIntrinsics k = D435At640x480();
  for (const double z : {1.0, 2.0, 4.0}) {
    RandomStream stream(21, "depth");
    const cv::Mat depth = model.Apply(Plane(z), k, stream);
    cv::Scalar mean, stddev;
    cv::meanStdDev(depth, mean, stddev, depth > 0);
    const double sigma_z = model.DepthSigma(z);
    // About 300000 valid pixels, correlated over a Gaussian of 1.5 px (an effective area of
    // 4 pi 1.5^2 = 28 px per independent value), so about 10000 independent values: the sample
    // std scatters by 1/sqrt(2 * 10000) = 0.7 %. The quantisation (1/32 px in disparity, 1 mm in
    // depth) adds at most 1.3 % of variance and second-order terms of fx B / d below 0.1 %, so
    // the 10 % is a loose bound.
    std::printf("plane at %g m: std %.3f mm (sigma_z %.3f mm), mean %+.3f mm from the plane\n", z,
                1e3 * stddev[0], 1e3 * sigma_z, 1e3 * (mean[0] - z));
    EXPECT_NEAR(stddev[0], sigma_z, 0.10 * sigma_z) << "z = " << z;
    // The mean sits above the plane by the second-order bias of z = fx B / d,
    // z (sigma_d / d)^2 (1.1 mm at 4 m); around that it scatters by sigma_z / sqrt(10000)
    // (0.7 mm at 4 m), and 4 of those bound it.
    const double d = DepthNoiseConfig{}.stereo_focal_px * DepthNoiseConfig{}.baseline_m / z;
    const double bias = z * std::pow(DepthNoiseConfig{}.subpixel_sigma_px / d, 2);
    EXPECT_NEAR(mean[0] - z, bias, 4.0 * sigma_z / std::sqrt(10000.0)) << "z = " << z;
  }
}

TEST(D435DepthTest, OutsideTheRangeIsZero) {
  DepthNoiseConfig config;
  config.min_range_m = 0.3;
  config.max_range_m = 5.0;
  const D435DepthModel model(config);
  // The range gate applies to the measured depth, so these planes lie many sigma_z outside it
  // (sigma_z is 0.3 mm at 0.25 m and 0.27 m at 8 m).
  for (const double z : {0.1, 0.25, 8.0, 12.0}) {
    RandomStream stream(22, "depth");
    cv::Mat fate;
    const cv::Mat depth = model.Apply(Plane(z), D435At640x480(), stream, &fate);
    EXPECT_EQ(cv::countNonZero(depth), 0) << "z = " << z;
  }
  for (const double z : {0.4, 4.5}) {
    RandomStream stream(22, "depth");
    const cv::Mat depth = model.Apply(Plane(z), D435At640x480(), stream);
    // Inside the range only the left band (fx B / z px of each row) is missing.
    EXPECT_GT(cv::countNonZero(depth), 0.85 * depth.total()) << "z = " << z;
  }
}

TEST(D435DepthTest, LeftBandWidthIsFocalTimesBaselineOverDepth) {
  const D435DepthModel model(DepthNoiseConfig{});
  const CameraIntrinsics k = D435At640x480();
  for (const double z : {0.5, 1.0, 2.0, 4.0}) {
    RandomStream stream(23, "depth");
    cv::Mat fate;
    model.Apply(Plane(z), k, stream, &fate);
    const double expected = k.fx * DepthNoiseConfig{}.baseline_m / z;
    for (int row = 0; row < fate.rows; row += 60) {
      int width = 0;
      while (width < fate.cols &&
             fate.at<std::uint8_t>(row, width) == std::uint8_t(DepthPixelFate::kLeftBand)) {
        ++width;
      }
      // The band ends at the first whole pixel the right imager sees: width = ceil(fB/z - 1/2),
      // within 1 px of f B / z as the datasheet's rule says.
      EXPECT_NEAR(width, expected, 1.0) << "z = " << z << ", row " << row;
      if (row == 0) std::printf("plane at %g m: left band %d px (f B / z = %.2f px)\n", z, width, expected);
    }
    EXPECT_EQ(CountFate(fate, DepthPixelFate::kLeftBand),
              fate.rows * static_cast<int>(std::ceil(expected - 0.5)));
  }
}

TEST(D435DepthTest, ValuesAreWholeMillimetres) {
  const D435DepthModel model(DepthNoiseConfig{});
  RandomStream stream(24, "depth");
  cv::Mat truth(480, 640, CV_32FC1);
  for (int r = 0; r < truth.rows; ++r) {
    for (int c = 0; c < truth.cols; ++c) truth.at<float>(r, c) = 0.8f + 0.004f * c + 0.001f * r;
  }
  const cv::Mat depth = model.Apply(truth, D435At640x480(), stream);
  int valid = 0;
  for (auto it = depth.begin<float>(); it != depth.end<float>(); ++it) {
    if (*it == 0.0f) continue;
    ++valid;
    const double mm = double(*it) * 1000.0;
    // A float holds k mm to within half an ulp: 2.4e-7 m at 4 m, i.e. 2.4e-4 mm.
    ASSERT_NEAR(mm, std::round(mm), 1e-3) << *it;
  }
  EXPECT_GT(valid, 250000);
}

TEST(D435DepthTest, DiscontinuitiesDropOrFly) {
  DepthNoiseConfig config;
  config.subpixel_sigma_px = 0.0;  // noise-free, so a flying pixel is recognisable by value
  config.disparity_step_px = 0.0;  // and no disparity rounding moves the truth
  config.left_band = false;
  const D435DepthModel model(config);
  cv::Mat truth = Plane(3.0);
  truth(cv::Rect(200, 150, 200, 150)).setTo(1.5);  // a box in front of a wall
  RandomStream stream(25, "depth");
  cv::Mat fate;
  const cv::Mat depth = model.Apply(truth, D435At640x480(), stream, &fate);
  // The box outline: the ring just inside the box (2 (200 + 150) - 4 = 696 px) and the ring
  // just outside it (2 (202 + 152) - 4 = 704 px) see both depths in their 3x3 neighbourhood.
  const int dropped = CountFate(fate, DepthPixelFate::kEdgeDropout);
  const int flying = CountFate(fate, DepthPixelFate::kFlyingPixel);
  const int on_edges = 696 + 704;
  // Each fate has probability 0.3 per edge pixel: binomial sd sqrt(1400 * 0.21) = 17; 6 sd.
  EXPECT_NEAR(dropped, 0.3 * on_edges, 100);
  EXPECT_NEAR(flying, 0.3 * on_edges, 100);
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      const auto f = static_cast<DepthPixelFate>(fate.at<std::uint8_t>(r, c));
      const float z = depth.at<float>(r, c);
      if (f == DepthPixelFate::kFlyingPixel) {
        ASSERT_GE(z, 1.5f);
        ASSERT_LE(z, 3.0f);
      } else if (f == DepthPixelFate::kEdgeDropout) {
        ASSERT_EQ(z, 0.0f);
      } else {
        // Away from the outline the noise-free depth is the truth, to the millimetre.
        ASSERT_NEAR(z, truth.at<float>(r, c), 5e-4) << r << "," << c;
      }
    }
  }
}

// A plane through the optical axis point at distance 2 m, tilted about the camera's x axis so
// that its normal is `tilt_deg` from the optical axis.
cv::Mat TiltedPlane(const CameraIntrinsics& k, double tilt_deg) {
  const double t = std::tan(tilt_deg * 3.14159265358979323846 / 180.0);
  cv::Mat z(480, 640, CV_32FC1);
  for (int r = 0; r < z.rows; ++r) {
    const double y = (r - k.cy) / k.fy;  // plane: Z + t Y = 2, with Y = y Z
    for (int c = 0; c < z.cols; ++c) {
      const double denominator = 1.0 + t * y;
      z.at<float>(r, c) = denominator > 0.05 ? static_cast<float>(2.0 / denominator) : 0.0f;
    }
  }
  return z;
}

TEST(D435DepthTest, GrazingSurfacesHaveHoles) {
  DepthNoiseConfig config;
  config.max_range_m = 100.0;
  config.left_band = false;  // the band would hide the row's first pixels
  const D435DepthModel model(config);
  const CameraIntrinsics k = D435At640x480();
  RandomStream stream(26, "depth");
  cv::Mat fate;
  model.Apply(TiltedPlane(k, 20.0), k, stream, &fate);
  // Seen within 20 + 32 deg (half the vertical field of view) of its normal: no grazing holes.
  EXPECT_EQ(CountFate(fate, DepthPixelFate::kGrazingHole), 0);

  model.Apply(TiltedPlane(k, 80.0), k, stream, &fate);
  // Along the centre row the ray (x, 0, 1) meets the plane's normal (0, sin 80, cos 80) at
  // cos(angle) = cos 80 / sqrt(1 + x^2): 80 deg at the centre, 82.3 deg at the sides. The
  // expected hole fraction is the mean of 1 - cos(angle) / cos 70 over the row; 640 Bernoulli
  // draws scatter by at most sqrt(0.25 / 640) = 0.02, and 0.06 is 3 of them.
  const double kPi = 3.14159265358979323846;
  const int centre_row = 240;
  int holes = 0;
  double expected = 0.0;
  for (int c = 0; c < fate.cols; ++c) {
    holes += fate.at<std::uint8_t>(centre_row, c) == std::uint8_t(DepthPixelFate::kGrazingHole);
    const double x = (c - k.cx) / k.fx;
    const double cos_angle = std::cos(80.0 * kPi / 180.0) / std::hypot(1.0, x);
    expected += (1.0 - cos_angle / std::cos(70.0 * kPi / 180.0)) / fate.cols;
  }
  EXPECT_NEAR(holes / 640.0, expected, 0.06);
}

TEST(D435DepthTest, SameSeedIsByteIdenticalAndAnotherStreamDiffers) {
  const D435DepthModel model(DepthNoiseConfig{});
  const CameraIntrinsics k = D435At640x480();
  cv::Mat truth = Plane(2.5);
  truth(cv::Rect(300, 100, 100, 200)).setTo(1.2);
  RandomStream a(5, "depth"), b(5, "depth"), c(5, "depth_2");
  const cv::Mat da = model.Apply(truth, k, a), db = model.Apply(truth, k, b),
                dc = model.Apply(truth, k, c);
  EXPECT_EQ(std::memcmp(da.data, db.data, da.total() * da.elemSize()), 0);
  EXPECT_NE(std::memcmp(da.data, dc.data, da.total() * da.elemSize()), 0);
}

TEST(D435DepthTest, NothingHitStaysZero) {
  const D435DepthModel model(DepthNoiseConfig{});
  RandomStream stream(27, "depth");
  cv::Mat fate;
  const cv::Mat depth = model.Apply(Plane(0.0), D435At640x480(), stream, &fate);
  EXPECT_EQ(cv::countNonZero(depth), 0);
  EXPECT_EQ(CountFate(fate, DepthPixelFate::kNoReturn), 480 * 640);
}

TEST(D435DepthTest, RejectsAnImageThatIsNotFloatDepth) {
  const D435DepthModel model(DepthNoiseConfig{});
  RandomStream stream(1, "depth");
  EXPECT_THROW(model.Apply(cv::Mat(4, 4, CV_16UC1), D435At640x480(), stream),
               std::invalid_argument);
}

}  // namespace
}  // namespace dve
