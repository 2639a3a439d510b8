#pragma once

#include <opencv2/core/mat.hpp>

#include "estimator/core/measurements.h"
#include "sim/random/random_stream.h"
#include "sim/scenario/depth_noise_config.h"

/// Intel RealSense D435 depth model applied to a true depth image.
namespace dve {

/// Where the model put each of its artefacts, for tests and for looking at frames.
enum class DepthPixelFate : unsigned char {
  kValid = 0,         ///< noisy depth reported
  kNoReturn = 1,      ///< nothing hit in the truth (depth 0 in, 0 out)
  kOutOfRange = 2,    ///< measured depth below min_range_m or beyond max_range_m
  kLeftBand = 3,      ///< the right imager does not see the point
  kEdgeDropout = 4,   ///< dropped at a depth discontinuity
  kFlyingPixel = 5,   ///< reported between fore- and background at a discontinuity
  kGrazingHole = 6,   ///< surface seen at a grazing angle
};

/// The D435 model for one configuration. Apply, per pixel of the true depth z:
///   1. discontinuities (3x3 neighbourhood spanning more than edge_jump_fraction of its nearest
///      depth): dropout with edge_dropout_probability, else a flying pixel (depth uniform
///      between the nearest and farthest neighbour) with flying_pixel_probability;
///   2. grazing angles: where the angle between the pixel's ray and the surface normal (from
///      the depth image's neighbours) exceeds grazing_hole_start_deg, a hole with probability
///      1 - cos(angle) / cos(start): 0 at the start angle, 1 at 90 deg;
///   3. disparity noise: d = f B / z + subpixel_sigma_px * n (f = stereo_focal_px), n a
///      unit-variance Gaussian field smoothed with correlation_length_px, d quantised to
///      disparity_step_px, z = f B / d;
///   4. invalid (0) when the measured z is outside [min_range_m, max_range_m], or in the left
///      band u < fx B / z - 1/2 of the image (the right imager, B to the right, sees the
///      point fx B / z pixels further left, outside the image);
///   5. z rounded to depth_unit_m.
/// Random numbers are drawn in a fixed order: the noise field row by row, then one uniform per
/// discontinuity or grazing pixel in raster order.
class D435DepthModel {
 public:
  /// Throws ConfigError when `config` is invalid.
  explicit D435DepthModel(const DepthNoiseConfig& config);

  /// `true_depth`: CV_32FC1 planar depth along the optical axis [m], 0 where nothing was hit;
  /// `intrinsics`: of that image (for the left band and the surface normals). Returns CV_32FC1 depth [m], 0 for
  /// invalid. `fate`, when given, receives a CV_8UC1 image of DepthPixelFate values.
  cv::Mat Apply(const cv::Mat& true_depth, const CameraIntrinsics& intrinsics,
                RandomStream& stream, cv::Mat* fate = nullptr) const;
  /// The same, writing into `depth` (and `fate`), whose buffers are reused when they already
  /// have the right size and type: a loop that keeps them saves an allocation per frame.
  void Apply(const cv::Mat& true_depth, const CameraIntrinsics& intrinsics, RandomStream& stream,
             cv::Mat& depth, cv::Mat* fate) const;

  /// First-order depth noise sigma_z = z^2 sigma_d / (f B) [m] at depth z [m].
  double DepthSigma(double z) const;

  const DepthNoiseConfig& config() const { return config_; }

 private:
  /// Unit-variance Gaussian noise field of `size`, smoothed with the correlation kernel; a view
  /// into `white` or `smooth` (scratch buffers).
  cv::Mat NoiseField(cv::Size size, RandomStream& stream, cv::Mat& white, cv::Mat& smooth) const;

  DepthNoiseConfig config_;
  /// 1-D Gaussian kernel (CV_32F), empty for white noise; scaled so that smoothing unit white
  /// noise with it along rows and columns leaves unit variance.
  cv::Mat kernel_;
};

}  // namespace dve
