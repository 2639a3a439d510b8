#include "estimator/features/features_config.h"

#include <algorithm>

namespace dve {

void VisualScoreConfig::Validate() const {
  RequireInRange("max_keypoints", max_keypoints, 1, 100000);
  RequireInRange("pyramid_levels", pyramid_levels, 1, 16);
  RequireInRange("pyramid_scale", pyramid_scale, 1.01, 4.0);
  RequireInRange("fast_threshold", fast_threshold, 1, 254);
  RequireInRange("orb_edge_threshold", orb_edge_threshold, 3, 200);
  RequireAtLeast("min_harris_score", min_harris_score, 0.0);
}

void DepthScoreConfig::Validate() const {
  RequireInRange("fill_min_neighbours", fill_min_neighbours, 1, 8);
  if (laplacian_neighbours != 4 && laplacian_neighbours != 8) {
    throw ConfigError("laplacian_neighbours",
                      "must be 4 or 8, got " + FormatValue(laplacian_neighbours));
  }
  RequirePositive("stereo_focal_px", stereo_focal_px);
  RequirePositive("stereo_baseline_m", stereo_baseline_m);
  RequireAtLeast("stereo_subpixel_px", stereo_subpixel_px, 0.0);
  RequireInRange("nms_radius_px", nms_radius_px, 1, 50);
  RequireInRange("min_gradient_angle_deg", min_gradient_angle_deg, 0.0, 90.0);
  RequireInRange("max_gradient_angle_deg", max_gradient_angle_deg, min_gradient_angle_deg, 90.0);
  RequireOneOf("keypoint_depth", keypoint_depth, {"pixel", "foreground"});
  RequireInRange("keypoint_depth_radius_px", keypoint_depth_radius_px, 1, 7);
}

void SelectionConfig::Validate() const {
  RequireInRange("gamma", gamma, 0.0, 1.0);
  RequirePositive("s_sat", s_sat);
  RequireInRange("target_count", target_count, 1, 100000);
  RequireInRange("oversampling", oversampling, 1.0, 100.0);
  RequirePositive("min_spacing_px", min_spacing_px);
  RequireInRange("max_spacing_px", max_spacing_px, min_spacing_px, 10000.0);
  RequireInRange("border_px", border_px, 0, 1000);
}

void BrandConfig::Validate() const {
  RequireOneOf("visual_test", visual_test, {"patch_mean_dark_noise", "patch_mean", "pixel"});
  RequireInRange("patch_half_size_px", patch_half_size_px, 0, 7);
  RequireInRange("dark_noise_intensity", dark_noise_intensity, 0.0, 255.0);
  RequireInRange("normal_angle_deg", normal_angle_deg, 0.0, 180.0);
  RequireInRange("depth_smoothing_half_size_px", depth_smoothing_half_size_px, 0, 20);
  RequireInRange("normal_step_px", normal_step_px, 1, 20);
  RequirePositive("scale_min", scale_min);
  RequireFinite("scale_offset", scale_offset);
  RequireAtLeast("scale_slope_per_m", scale_slope_per_m, 0.0);
  RequireAtLeast("scale_depth_floor_m", scale_depth_floor_m, 0.0);
  RequirePositive("scale_divisor", scale_divisor);
  RequireInRange("orientation_radius_px", orientation_radius_px, 1, 100);
  RequireAtLeast("orientation_depth_weight", orientation_depth_weight, 0.0);
  RequirePositive("orientation_max_depth_offset_m", orientation_max_depth_offset_m);
}

double BrandConfig::PatternScale(double depth_m) const {
  const double d = std::max(scale_depth_floor_m, depth_m);
  return std::max(scale_min, (scale_offset - scale_slope_per_m * d) / scale_divisor);
}

void MatchConfig::Validate() const {
  RequireInRange("search_grid_step_px", search_grid_step_px, 1, 8);
  RequireAtLeast("search_coarse_beyond_px", search_coarse_beyond_px, 0);
  RequireInRange("search_ratio", search_ratio, 0.01, 1.0);
  RequireAtLeast("search_exclusion_px", search_exclusion_px, 0.0);
  RequireInRange("search_min_bits", search_min_bits, 0, 256);
  RequireInRange("template_step_px", template_step_px, 1, 8);
  RequirePositive("template_clip_m", template_clip_m);
  RequirePositive("template_max_cost_m", template_max_cost_m);
  RequireAtLeast("template_noise_factor", template_noise_factor, 0.0);
  RequireAtLeast("spread_margin_sigma", spread_margin_sigma, 0.0);
  RequireInRange("template_min_valid_fraction", template_min_valid_fraction, 0.0, 1.0);
}

void FeaturesConfig::Validate() const {
  ValidateNested("visual", visual);
  ValidateNested("depth", depth);
  ValidateNested("selection", selection);
  ValidateNested("brand", brand);
  ValidateNested("match", match);
}

}  // namespace dve
