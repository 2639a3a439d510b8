#pragma once

#include "estimator/core/config.h"
#include "estimator/core/stereo_depth.h"

namespace dve {

/// Intel RealSense D435 depth model, applied to the true (rendered) depth image.
///
/// Noise lives in the disparity of the stereo pair, d = f B / z with the stereo imagers' focal
/// length f = stereo_focal_px and baseline B, so sigma_z = z^2 * subpixel_sigma_px / (f B),
/// whatever the resolution of the registered image. Geometry: the depth image is the left
/// imager's (depth_width_px x depth_height_px, focal f, centred principal point); the right
/// imager sits B along its x axis and the colour camera, to which depth is registered,
/// color_offset_m along it. A point has depth only when the left and the right imager both see
/// it: the left band (f B / z depth pixels at the left edge, mostly outside the narrower colour
/// view) and the occlusion shadow left of every foreground edge follow from that.
/// Defaults: the D435 (B = 50 mm, 640x480 depth mode f = 384.2 px, colour camera 15 mm beyond
/// the left imager, Intel's recommended subpixel figure 0.08 px, 1/32 px disparity steps, 1 mm
/// depth unit); research notes, section 4.
struct DepthNoiseConfig {
  double baseline_m = 0.05;          ///< stereo baseline B [m]
  /// Focal length of the stereo imagers [px]: the D435's 640x480 depth mode, measured on one
  /// unit (realsense-ros #2788).
  double stereo_focal_px = 384.2;
  int depth_width_px = 640;   ///< the depth imager's image width [px] (principal point centred)
  int depth_height_px = 480;  ///< the depth imager's image height [px]
  /// Position of the colour camera along the depth imager's x axis [m]: the D435's colour
  /// camera sits 15 mm from the left imager, on the side away from the right imager.
  double color_offset_m = -0.015;
  double subpixel_sigma_px = 0.08;   ///< disparity noise sigma_d [px]
  double disparity_step_px = 1.0 / 32.0;  ///< subpixel resolution of the matcher [px] (0: none)
  double depth_unit_m = 0.001;       ///< depth quantisation step [m]
  /// Nearest valid depth [m]: the D435's MinZ = f B / 126 px (126 px disparity search), 0.15 m
  /// at 640x480 and 0.17 m at 848x480. The paper trusts the D435 from 0.75 m; set 0.75 for its
  /// reliable range.
  double min_range_m = 0.15;
  /// Farthest valid depth [m]: the paper's reliable range ends at 6.0 m (the device reports
  /// farther, with sigma_z above 0.13 m).
  double max_range_m = 6.0;
  /// Invalidate what the right imager cannot see: the band at the left edge of the depth
  /// imager (u < f B / z) and what the left imager does not see at all.
  bool left_band = true;
  /// Invalidate what a foreground object hides from the right imager (the stereo occlusion
  /// shadow, f B (1/z_fore - 1/z_back) depth pixels left of its edge) or from the left imager
  /// (the hole registration to the colour camera leaves, |color_offset_m| in place of B).
  bool occlusion_shadow = true;
  /// Standard deviation of the Gaussian kernel that correlates the disparity noise [px]
  /// (0 = white). Assumption: the matcher's census window and post-filter spread errors over
  /// a few pixels.
  double correlation_length_px = 1.5;
  /// A pixel is on a depth discontinuity when its 3x3 neighbourhood spans more than this
  /// fraction of its nearest depth.
  double edge_jump_fraction = 0.05;
  /// Probability that a discontinuity pixel returns no depth (assumption).
  double edge_dropout_probability = 0.3;
  /// Probability that a discontinuity pixel is a flying pixel, its depth drawn uniformly between
  /// the fore- and background (assumption; the rest keep their own depth).
  double flying_pixel_probability = 0.3;
  /// Surfaces seen at a larger angle between ray and normal start to lose depth: the hole
  /// probability is 1 - cos(angle) / cos(start), from 0 here to 1 at 90 deg (assumption).
  double grazing_hole_start_deg = 70.0;
  /// The static part of the error, fixed for one unit and one run (the estimator is not told):
  /// a smooth disparity offset field of this standard deviation [px] (assumption: half the
  /// temporal noise, from calibration residuals) ...
  double static_disparity_sigma_px = 0.04;
  /// ... correlated over a Gaussian of this many depth pixels (assumption) ...
  double static_correlation_px = 40.0;
  /// ... and a depth scale error (1 + e) z with e drawn once, of this standard deviation
  /// (assumption: 0.7 %, so that Intel's "under 2 % at 2 m" is three sigma).
  double scale_error_sigma = 0.007;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("baseline_m", baseline_m);
    a.Field("stereo_focal_px", stereo_focal_px);
    a.Field("depth_width_px", depth_width_px);
    a.Field("depth_height_px", depth_height_px);
    a.Field("color_offset_m", color_offset_m);
    a.Field("subpixel_sigma_px", subpixel_sigma_px);
    a.Field("disparity_step_px", disparity_step_px);
    a.Field("depth_unit_m", depth_unit_m);
    a.Field("min_range_m", min_range_m);
    a.Field("max_range_m", max_range_m);
    a.Field("left_band", left_band);
    a.Field("occlusion_shadow", occlusion_shadow);
    a.Field("correlation_length_px", correlation_length_px);
    a.Field("edge_jump_fraction", edge_jump_fraction);
    a.Field("edge_dropout_probability", edge_dropout_probability);
    a.Field("flying_pixel_probability", flying_pixel_probability);
    a.Field("grazing_hole_start_deg", grazing_hole_start_deg);
    a.Field("static_disparity_sigma_px", static_disparity_sigma_px);
    a.Field("static_correlation_px", static_correlation_px);
    a.Field("scale_error_sigma", scale_error_sigma);
  }
  void Validate() const;

  /// The stereo pair's noise (the one sigma_z formula, estimator/core/stereo_depth.h).
  StereoDepthSpec stereo() const { return {stereo_focal_px, baseline_m, subpixel_sigma_px}; }
};

}  // namespace dve
