#include "sim/scenario/depth_noise_config.h"

namespace dve {

void DepthNoiseConfig::Validate() const {
  RequireInRange("baseline_m", baseline_m, 1e-3, 10.0);
  RequireInRange("stereo_focal_px", stereo_focal_px, 1.0, 1e5);
  RequireInRange("depth_width_px", depth_width_px, 16, 10000);
  RequireInRange("depth_height_px", depth_height_px, 16, 10000);
  RequireInRange("color_offset_m", color_offset_m, -1.0, 1.0);
  RequireInRange("subpixel_sigma_px", subpixel_sigma_px, 0.0, 10.0);
  RequireInRange("disparity_step_px", disparity_step_px, 0.0, 1.0);
  RequireInRange("depth_unit_m", depth_unit_m, 1e-6, 0.1);
  RequireAtLeast("min_range_m", min_range_m, 0.0);
  RequirePositive("max_range_m", max_range_m);
  if (max_range_m <= min_range_m) {
    throw ConfigError("max_range_m", "must be above min_range_m (" + FormatValue(min_range_m) +
                                         "), got " + FormatValue(max_range_m));
  }
  RequireInRange("correlation_length_px", correlation_length_px, 0.0, 50.0);
  RequirePositive("edge_jump_fraction", edge_jump_fraction);
  RequireInRange("edge_dropout_probability", edge_dropout_probability, 0.0, 1.0);
  RequireInRange("flying_pixel_probability", flying_pixel_probability, 0.0, 1.0);
  if (edge_dropout_probability + flying_pixel_probability > 1.0) {
    throw ConfigError("flying_pixel_probability",
                      "plus edge_dropout_probability must be <= 1, got " +
                          FormatValue(edge_dropout_probability + flying_pixel_probability));
  }
  RequireInRange("grazing_hole_start_deg", grazing_hole_start_deg, 0.0, 90.0);
  RequireInRange("static_disparity_sigma_px", static_disparity_sigma_px, 0.0, 10.0);
  RequireInRange("static_correlation_px", static_correlation_px, 1.0, 1000.0);
  RequireInRange("scale_error_sigma", scale_error_sigma, 0.0, 0.2);
}

}  // namespace dve
