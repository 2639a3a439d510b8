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
  kOcclusionShadow = 7,  ///< hidden from the right (or the left) imager by a nearer surface
  kOutsideDepthView = 8,  ///< outside the left imager's field of view
};

/// The D435 model for one configuration and one unit. Apply, per pixel of the true depth z
/// (registered to the colour camera, whose intrinsics the caller passes):
///   1. discontinuities (3x3 neighbourhood spanning more than edge_jump_fraction of its nearest
///      depth): dropout with edge_dropout_probability, else a flying pixel (depth uniform
///      between the nearest and farthest neighbour) with flying_pixel_probability;
///   2. grazing angles: where the angle between the pixel's ray and the surface normal (from
///      the depth image's neighbours) exceeds grazing_hole_start_deg, a hole with probability
///      1 - cos(angle) / cos(start): 0 at the start angle, 1 at 90 deg;
///   3. disparity noise: d = f B / z + subpixel_sigma_px * n + s (f = stereo_focal_px), n a
///      unit-variance Gaussian field smoothed with correlation_length_px, s the unit's static
///      offset field; d quantised to disparity_step_px, z = (1 + e) f B / d with the unit's
///      scale error e;
///   4. invalid (0) when the measured z is outside [min_range_m, max_range_m], outside the left
///      imager's view, in its left band (the right imager, B to the right, sees the point
///      f B / z depth pixels further left, outside its image), or in an occlusion shadow: a
///      nearer point of the same row, to the right, covers it as the right imager sees it
///      (from the colour camera that is a band of fx (B - color_offset_m)
///      (1/z_fore - 1/z_back) pixels, the stereo shadow and the registration hole together);
///   5. z rounded to depth_unit_m.
/// Random numbers come in a fixed order from `stream`: first the noise field's (the seed of a
/// FourLaneStream that draws it row by row; for white noise, correlation_length_px 0, ziggurat
/// normals from `stream` itself), then the seed of a FourLaneStream that draws for each row a
/// 16-bit uniform for every pixel (the draws of steps 1 and 2, taken whether or not the pixel
/// has an artefact, so that the whole row is decided in vector instructions). The unit's
/// static errors come from their own stream, once, when the unit is made.
class D435DepthModel {
 public:
  /// An ideal unit: no static error (the static_* and scale keys are not used). Throws
  /// ConfigError when `config` is invalid.
  explicit D435DepthModel(const DepthNoiseConfig& config);
  /// One unit with its static errors drawn from `unit_stream`, for images of `color`
  /// (Apply then requires those intrinsics).
  D435DepthModel(const DepthNoiseConfig& config, const CameraIntrinsics& color,
                 RandomStream unit_stream);

  /// `true_depth`: CV_32FC1 planar depth along the optical axis [m], 0 where nothing was hit;
  /// `intrinsics`: of that image (for the left band and the surface normals). Returns CV_32FC1 depth [m], 0 for
  /// invalid. `fate`, when given, receives a CV_8UC1 image of DepthPixelFate values.
  cv::Mat Apply(const cv::Mat& true_depth, const CameraIntrinsics& intrinsics,
                RandomStream& stream, cv::Mat* fate = nullptr) const;
  /// The same, writing into `depth` (and `fate`), whose buffers are reused when they already
  /// have the right size and type: a loop that keeps them saves an allocation per frame.
  void Apply(const cv::Mat& true_depth, const CameraIntrinsics& intrinsics, RandomStream& stream,
             cv::Mat& depth, cv::Mat* fate) const;

  /// First-order temporal depth noise sigma_z = z^2 sigma_d / (f B) [m] at depth z [m].
  double DepthSigma(double z) const;

  const DepthNoiseConfig& config() const { return config_; }
  /// The unit's depth scale error e (0 for an ideal unit).
  double scale_error() const { return scale_error_; }
  /// The unit's static disparity offset [px] per pixel of the colour image (CV_32FC1; empty
  /// for an ideal unit).
  const cv::Mat& static_disparity_px() const { return static_disparity_px_; }

 private:
  /// Unit-variance Gaussian noise field of `size`, smoothed with the correlation kernel; a view
  /// into `white` or `smooth` (scratch buffers).
  cv::Mat NoiseField(cv::Size size, RandomStream& stream, cv::Mat& white, cv::Mat& smooth) const;

  DepthNoiseConfig config_;
  CameraIntrinsics unit_intrinsics_;  ///< the images the unit's static errors are drawn for
  double scale_error_ = 0.0;
  cv::Mat static_disparity_px_;
  /// 1-D Gaussian kernel (CV_32F), empty for white noise; scaled so that smoothing unit white
  /// noise with it along rows and columns leaves unit variance.
  cv::Mat kernel_;
};

}  // namespace dve
