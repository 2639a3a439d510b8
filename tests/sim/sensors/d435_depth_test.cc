#include "sim/sensors/d435_depth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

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

// The colour camera the loop registers depth to (render defaults: 640x480, 42.64 deg vertical).
CameraIntrinsics Colour640x480() {
  CameraIntrinsics k;
  k.fx = k.fy = 615.0;
  k.cx = 319.5;
  k.cy = 239.5;
  return k;
}

// Depth in the depth imager's own pixels: no colour camera offset.
DepthNoiseConfig InDepthImagerPixels() {
  DepthNoiseConfig config;
  config.color_offset_m = 0.0;
  return config;
}

cv::Mat Plane(double z) { return cv::Mat(480, 640, CV_32FC1, cv::Scalar(z)); }

int CountFate(const cv::Mat& fate, DepthPixelFate which) {
  return cv::countNonZero(fate == static_cast<int>(which));
}

TEST(D435DepthTest, StandardDeviationOnAPlaneMatchesSigmaZ) {
  DepthNoiseConfig config;
  config.max_range_m = 10.0;  // so that the plane at 6 m is not cut in half by the range gate
  const D435DepthModel model(config);
  const CameraIntrinsics k = Colour640x480();  // as in the loop: colour 615 px, depth 384.2 px
  for (const double z : {0.5, 1.0, 2.0, 4.0, 6.0}) {
    RandomStream stream(21, "depth");
    const cv::Mat depth = model.Apply(Plane(z), k, stream);
    cv::Scalar mean, stddev;
    cv::meanStdDev(depth, mean, stddev, depth > 0);
    const double sigma_z = model.DepthSigma(z);
    // About 300000 valid pixels, correlated over a Gaussian of 1.5 px (an effective area of
    // 4 pi 1.5^2 = 28 px per independent value), so about 10000 independent values: the sample
    // std scatters by 1/sqrt(2 * 10000) = 0.7 %. The quantisation (1/32 px in disparity, 1 mm in
    // depth) adds at most 1.3 % of variance beyond 1 m (8 % at 0.5 m, where 1 mm steps are
    // sigma_z) and second-order terms of f B / d below 0.2 %, so the 10 % holds.
    std::printf("plane at %g m: std %.3f mm (sigma_z %.3f mm), mean %+.3f mm from the plane\n", z,
                1e3 * stddev[0], 1e3 * sigma_z, 1e3 * (mean[0] - z));
    EXPECT_NEAR(stddev[0], sigma_z, 0.10 * sigma_z) << "z = " << z;
    // The mean sits above the plane by the second-order bias of z = f B / d,
    // z (sigma_d / d)^2 (1.1 mm at 4 m); around that it scatters by sigma_z / sqrt(10000)
    // (0.7 mm at 4 m), and 4 of those bound it, plus half the 1 mm depth step.
    const double d = config.stereo_focal_px * config.baseline_m / z;
    const double bias = z * std::pow(config.subpixel_sigma_px / d, 2);
    EXPECT_NEAR(mean[0] - z, bias, 4.0 * sigma_z / std::sqrt(10000.0) + 5e-4) << "z = " << z;
  }
}

// The correlation of the temporal noise between pixels d apart along a row and down a column,
// against that of white noise smoothed with the model's kernel: sum_i g_i g_(i+d) / sum_i g_i^2
// for the sampled Gaussian g of correlation_length_px (radius ceil(3 sigma)). Sigma 1.5 px
// (the default) and 3 px take the model's two filter loops (fixed radius up to 6, any radius).
TEST(D435DepthTest, TemporalNoiseHasTheCorrelationOfItsKernel) {
  for (const double sigma_px : {1.5, 3.0}) {
    DepthNoiseConfig config;
    config.correlation_length_px = sigma_px;
    const D435DepthModel model(config);
    const double z = 1.0;
    RandomStream stream(5, "depth");
    const int radius = static_cast<int>(std::ceil(3.0 * sigma_px));
    const cv::Mat g = cv::getGaussianKernel(2 * radius + 1, sigma_px, CV_64F);
    const auto expected = [&](int d) {
      double lagged = 0.0, zero = 0.0;
      for (int i = 0; i + d < g.rows; ++i) lagged += g.at<double>(i) * g.at<double>(i + d);
      for (int i = 0; i < g.rows; ++i) zero += g.at<double>(i) * g.at<double>(i);
      return lagged / zero;
    };
    // Sums over the central part of 8 frames of a plane at 1 m (sigma_z 4.2 mm, against the
    // 1 mm depth step and 1/32 px disparity step, whose white error lowers each correlation by
    // about 1.5 %).
    double sum_sq = 0.0, along_row[4] = {}, down_column[4] = {};
    for (int frame = 0; frame < 8; ++frame) {
      const cv::Mat depth = model.Apply(Plane(z), Colour640x480(), stream);
      for (int r = 60; r < 420; ++r) {
        for (int c = 60; c < 580; ++c) {
          const double e = depth.at<float>(r, c) - z;
          sum_sq += e * e;
          for (int d = 1; d <= 3; ++d) {
            along_row[d] += e * (depth.at<float>(r, c + d) - z);
            down_column[d] += e * (depth.at<float>(r + d, c) - z);
          }
        }
      }
    }
    for (int d = 1; d <= 3; ++d) {
      EXPECT_NEAR(along_row[d] / sum_sq, expected(d), 0.03)
          << "sigma " << sigma_px << ", lag " << d;
      EXPECT_NEAR(down_column[d] / sum_sq, expected(d), 0.03)
          << "sigma " << sigma_px << ", lag " << d;
    }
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

int LeftBandWidth(const cv::Mat& fate, int row) {
  int width = 0;
  while (width < fate.cols &&
         fate.at<std::uint8_t>(row, width) == std::uint8_t(DepthPixelFate::kLeftBand)) {
    ++width;
  }
  return width;
}

TEST(D435DepthTest, LeftBandWidthIsFocalTimesBaselineOverDepth) {
  // In the depth imager's own pixels.
  const D435DepthModel model(InDepthImagerPixels());
  const CameraIntrinsics k = D435At640x480();
  for (const double z : {0.5, 1.0, 2.0, 4.0}) {
    RandomStream stream(23, "depth");
    cv::Mat fate;
    model.Apply(Plane(z), k, stream, &fate);
    const double expected = k.fx * DepthNoiseConfig{}.baseline_m / z;
    for (int row = 0; row < fate.rows; row += 60) {
      // The band ends at the first whole pixel the right imager sees: width = ceil(fB/z - 1/2),
      // within 1 px of f B / z as the datasheet's rule says.
      const int width = LeftBandWidth(fate, row);
      EXPECT_NEAR(width, expected, 1.0) << "z = " << z << ", row " << row;
      if (row == 0) std::printf("plane at %g m: left band %d px (f B / z = %.2f px)\n", z, width, expected);
    }
    EXPECT_EQ(CountFate(fate, DepthPixelFate::kLeftBand),
              fate.rows * static_cast<int>(std::ceil(expected - 0.5)));
  }
}

TEST(D435DepthTest, LeftBandMostlyFallsOutsideTheColourView) {
  // Registered to the colour camera (615 px, 55 deg wide against the depth imager's 80 deg,
  // 15 mm further from the right imager), the band's right edge is at colour column
  // cx + fx (f (B - c) / z - (W_d - 1) / 2 - 1/2) / f: 74 px at 0.15 m, 8 px at 0.2 m, and
  // left of the image beyond 0.21 m.
  const DepthNoiseConfig config;
  DepthNoiseConfig near_config = config;
  near_config.min_range_m = 0.05;
  const D435DepthModel model(near_config);
  const CameraIntrinsics k = Colour640x480();
  for (const double z : {0.15, 0.2, 0.5, 2.0}) {
    RandomStream stream(23, "depth");
    cv::Mat fate;
    model.Apply(Plane(z), k, stream, &fate);
    const double f = config.stereo_focal_px;
    const double edge = k.cx + k.fx * (f * (config.baseline_m - config.color_offset_m) / z -
                                       0.5 * (config.depth_width_px - 1) - 0.5) / f;
    const int expected = std::max(0, static_cast<int>(std::ceil(edge - 0.5 + 1e-9)));
    std::printf("colour view, plane at %g m: left band %d px (formula %d)\n", z,
                LeftBandWidth(fate, 240), expected);
    EXPECT_NEAR(LeftBandWidth(fate, 240), expected, 1) << "z = " << z;
    if (z >= 0.5) {
      EXPECT_EQ(CountFate(fate, DepthPixelFate::kLeftBand), 0) << "z = " << z;
    }
  }
}

// A fronto-parallel box face at z_fore in front of a wall at z_back, columns 300-399.
cv::Mat BoxBeforeWall(double z_fore, double z_back) {
  cv::Mat truth = Plane(z_back);
  truth(cv::Rect(300, 0, 100, 480)).setTo(z_fore);
  return truth;
}

// Zero-depth pixels in row 240 directly left of the box's left edge (column 300).
int ShadowWidth(const cv::Mat& depth) {
  int width = 0;
  while (width < 300 && depth.at<float>(240, 299 - width) == 0.0f) ++width;
  return width;
}

DepthNoiseConfig NoiseFreeEdges(DepthNoiseConfig config) {
  config.subpixel_sigma_px = 0.0;
  config.disparity_step_px = 0.0;
  config.edge_dropout_probability = 0.0;
  config.flying_pixel_probability = 0.0;
  return config;
}

TEST(D435DepthTest, OcclusionShadowWidthMatchesTheFormula) {
  for (const auto& [z_fore, z_back] : {std::pair{1.0, 3.0}, std::pair{0.8, 1.5}, std::pair{2.0, 5.0}}) {
    // In the depth imager's pixels: the stereo shadow alone, f B (1/z_fore - 1/z_back).
    {
      const D435DepthModel model(NoiseFreeEdges(InDepthImagerPixels()));
      const CameraIntrinsics k = D435At640x480();
      RandomStream stream(28, "depth");
      cv::Mat fate;
      const cv::Mat depth = model.Apply(BoxBeforeWall(z_fore, z_back), k, stream, &fate);
      const double expected = k.fx * 0.05 * (1.0 / z_fore - 1.0 / z_back);
      std::printf("depth imager, box %g m before wall %g m: shadow %d px (f B dz = %.2f px)\n",
                  z_fore, z_back, ShadowWidth(depth), expected);
      EXPECT_NEAR(ShadowWidth(depth), expected, 1.0);
      EXPECT_EQ(fate.at<std::uint8_t>(240, 299), std::uint8_t(DepthPixelFate::kOcclusionShadow));
      // The right side of the box casts none.
      EXPECT_GT(depth.at<float>(240, 400), 0.0f);
    }
    // In the colour camera the loop uses, 15 mm beyond the left imager: the stereo shadow and
    // the registration hole together, fx (B + 0.015) (1/z_fore - 1/z_back).
    {
      const DepthNoiseConfig config = NoiseFreeEdges(DepthNoiseConfig{});
      const D435DepthModel model(config);
      const CameraIntrinsics k = Colour640x480();
      RandomStream stream(28, "depth");
      const cv::Mat depth = model.Apply(BoxBeforeWall(z_fore, z_back), k, stream);
      const double expected =
          k.fx * (config.baseline_m - config.color_offset_m) * (1.0 / z_fore - 1.0 / z_back);
      std::printf("colour camera, box %g m before wall %g m: shadow %d px (formula %.2f px)\n",
                  z_fore, z_back, ShadowWidth(depth), expected);
      EXPECT_NEAR(ShadowWidth(depth), expected, 1.0);
    }
  }
}

TEST(D435DepthTest, NoShadowWithoutAnOccluder) {
  const D435DepthModel model(NoiseFreeEdges(DepthNoiseConfig{}));
  RandomStream stream(29, "depth");
  cv::Mat fate;
  // A plane tilted about the vertical axis, receding to the right (z from 1 m to 3 m).
  cv::Mat truth(480, 640, CV_32FC1);
  for (int c = 0; c < 640; ++c) truth.col(c).setTo(1.0 + 2.0 * c / 639.0);
  model.Apply(truth, Colour640x480(), stream, &fate);
  EXPECT_EQ(CountFate(fate, DepthPixelFate::kOcclusionShadow), 0);
}

// Static part: the same unit over two frames keeps its offset field, another unit has its own.
TEST(D435DepthTest, StaticErrorIsTheSameInEveryFrameOfAUnit) {
  DepthNoiseConfig config;
  config.disparity_step_px = 0.0;
  const CameraIntrinsics k = Colour640x480();
  const D435DepthModel unit(config, k, RandomStream(30, "depth_unit"));
  const double z = 2.0;
  const double fb = config.stereo_focal_px * config.baseline_m;
  // Disparity error of a frame: f B / z_measured, back through the unit's scale error.
  const auto disparity_error = [&](const D435DepthModel& model, const char* stream_name) {
    RandomStream stream(32, stream_name);
    const cv::Mat depth = model.Apply(Plane(z), k, stream);
    cv::Mat error(depth.size(), CV_64FC1, cv::Scalar(0.0));
    cv::Mat valid = depth > 0.0f;
    for (int r = 0; r < depth.rows; ++r) {
      for (int c = 0; c < depth.cols; ++c) {
        const float d = depth.at<float>(r, c);
        if (d > 0.0f) error.at<double>(r, c) = (1.0 + model.scale_error()) * fb / d - fb / z;
      }
    }
    return std::pair{error, valid};
  };
  const auto [e1, valid1] = disparity_error(unit, "depth");
  const auto [e2, valid2] = disparity_error(unit, "depth_2");
  cv::Mat valid = valid1 & valid2;
  const cv::Mat s1 = unit.static_disparity_px();
  cv::Mat s1_64;
  s1.convertTo(s1_64, CV_64F);
  const double static_variance = cv::mean(s1_64.mul(s1_64), valid)[0];
  // Frame to frame, the same unit's errors share the static field: their covariance is its
  // variance. The temporal parts (0.08 px, independent between frames, ~10000 independent
  // values, 1 mm steps 0.02 px at 2 m) add a scatter of 0.08^2 / 100 = 6.4e-5 px^2 to the
  // covariance, against a static variance of about 0.04^2 = 1.6e-3: 10 % is over 2.5 of it.
  const double covariance = cv::mean(e1.mul(e2), valid)[0];
  std::printf("static part: covariance of two frames %.3g px^2, static variance %.3g px^2\n",
              covariance, static_variance);
  EXPECT_NEAR(covariance, static_variance, 0.1 * static_variance);
  // The difference of two frames holds only the temporal parts: variance 2 x 0.08^2.
  cv::Scalar mean_d, sd_d;
  cv::meanStdDev(e1 - e2, mean_d, sd_d, valid);
  EXPECT_NEAR(sd_d[0] * sd_d[0], 2.0 * 0.08 * 0.08, 0.1 * 2.0 * 0.08 * 0.08);
  // Another unit has another field: the covariance of its errors with this unit's is near 0.
  // Two smooth fields have only a few dozen independent blobs, so one pair's covariance
  // scatters by about a sixth of the variance (one pair against a bound of a third failed
  // for one draw of the noise): the mean over 24 other units is taken, whose scatter is
  // 0.035 of the variance.
  constexpr int kOtherUnits = 24;
  double cross_covariance = 0.0;
  for (int seed = 31; seed < 31 + kOtherUnits; ++seed) {
    const D435DepthModel other(config, k, RandomStream(seed, "depth_unit"));
    const auto [e3, valid3] = disparity_error(other, "depth_2");
    const double pair = cv::mean(e1.mul(e3), valid1 & valid3)[0];
    cross_covariance += pair / kOtherUnits;
  }
  std::printf("mean covariance with %d other units %.3g px^2\n", kOtherUnits, cross_covariance);
  EXPECT_LT(std::abs(cross_covariance), 0.25 * static_variance);
  // The field has the configured spread (a few dozen blobs: within a factor of 2).
  EXPECT_GT(std::sqrt(static_variance), 0.5 * config.static_disparity_sigma_px);
  EXPECT_LT(std::sqrt(static_variance), 2.0 * config.static_disparity_sigma_px);
}

TEST(D435DepthTest, ScaleErrorsOfUnitsHaveTheConfiguredSpread) {
  DepthNoiseConfig config;
  config.static_disparity_sigma_px = 0.0;
  const CameraIntrinsics k = Colour640x480();
  double sum_sq = 0.0;
  const int units = 200;
  for (int i = 0; i < units; ++i) {
    const D435DepthModel unit(config, k, RandomStream(100 + i, "depth_unit"));
    sum_sq += unit.scale_error() * unit.scale_error();
  }
  // 200 draws: the sample sd scatters by 1/sqrt(400) = 5 %; 20 % is 4 of that.
  EXPECT_NEAR(std::sqrt(sum_sq / units), config.scale_error_sigma, 0.2 * config.scale_error_sigma);
  // And the depth carries it: the mean over a plane at 2 m is (1 + e) z.
  const D435DepthModel unit(config, k, RandomStream(7, "depth_unit"));
  RandomStream stream(33, "depth");
  const cv::Mat depth = unit.Apply(Plane(2.0), k, stream);
  const double mean = cv::mean(depth, depth > 0.0f)[0];
  // The temporal noise's mean over ~10000 independent values: 17 mm / 100; bias 0.1 mm.
  EXPECT_NEAR(mean, 2.0 * (1.0 + unit.scale_error()), 1e-3);
}

TEST(D435DepthTest, AUnitRejectsOtherIntrinsics) {
  const D435DepthModel unit(DepthNoiseConfig{}, Colour640x480(), RandomStream(1, "depth_unit"));
  RandomStream stream(1, "depth");
  EXPECT_THROW(unit.Apply(Plane(2.0), D435At640x480(), stream), std::invalid_argument);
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
  config.occlusion_shadow = false;  // the shadow would hide part of the outer ring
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
