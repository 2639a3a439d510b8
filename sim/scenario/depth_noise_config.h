#pragma once

#include "estimator/core/config.h"

namespace dve {

/// Intel RealSense D435 depth model, applied to the true (rendered) depth image.
///
/// Noise lives in the disparity of the stereo pair, d = f B / z with the stereo imagers' focal
/// length f = stereo_focal_px and baseline B, so sigma_z = z^2 * subpixel_sigma_px / (f B),
/// whatever the resolution of the registered image. The invalid band at the left edge spans
/// the angle B / z, i.e. fx B / z pixels of the registered image (fx its own focal length).
/// Defaults: the D435 (B = 50 mm, 640x480 depth mode f = 384.2 px, Intel's recommended
/// subpixel figure 0.08 px, 1/32 px disparity steps, 1 mm depth unit); research notes,
/// section 4.
struct DepthNoiseConfig {
  double baseline_m = 0.05;          ///< stereo baseline B [m]
  /// Focal length of the stereo imagers [px]: the D435's 640x480 depth mode, measured on one
  /// unit (realsense-ros #2788).
  double stereo_focal_px = 384.2;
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
  /// Invalidate the band at the left image edge that the right imager cannot see
  /// (u < fx B / z).
  bool left_band = true;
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

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("baseline_m", baseline_m);
    a.Field("stereo_focal_px", stereo_focal_px);
    a.Field("subpixel_sigma_px", subpixel_sigma_px);
    a.Field("disparity_step_px", disparity_step_px);
    a.Field("depth_unit_m", depth_unit_m);
    a.Field("min_range_m", min_range_m);
    a.Field("max_range_m", max_range_m);
    a.Field("left_band", left_band);
    a.Field("correlation_length_px", correlation_length_px);
    a.Field("edge_jump_fraction", edge_jump_fraction);
    a.Field("edge_dropout_probability", edge_dropout_probability);
    a.Field("flying_pixel_probability", flying_pixel_probability);
    a.Field("grazing_hole_start_deg", grazing_hole_start_deg);
  }
  void Validate() const;
};

}  // namespace dve
