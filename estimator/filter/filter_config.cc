#include "estimator/filter/filter_config.h"

#include <string>

namespace dve {
namespace {

void RequireFiniteVector(const std::string& key, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) RequireFinite(key + "[" + std::to_string(i) + "]", v[i]);
}

}  // namespace

void FilterImuNoiseConfig::Validate() const {
  RequireAtLeast("gyro_noise_density", gyro_noise_density, 0.0);
  RequireAtLeast("gyro_bias_random_walk", gyro_bias_random_walk, 0.0);
  RequireAtLeast("accel_noise_density", accel_noise_density, 0.0);
  RequireAtLeast("accel_bias_random_walk", accel_bias_random_walk, 0.0);
}

void FilterExtrinsicsConfig::Validate() const {
  RequireFiniteVector("p_IC_m", p_IC_m);
  RequireFiniteVector("rpy_IC_deg", rpy_IC_deg);
  RequireFiniteVector("p_IB_m", p_IB_m);
  RequireFiniteVector("rpy_IB_deg", rpy_IB_deg);
}

void FilterFeatureConfig::Validate() const {
  RequireInRange("max_features", max_features, 1, 100);
  RequirePositive("pixel_noise_px", pixel_noise_px);
  RequirePositive("depth_pixel_noise_px", depth_pixel_noise_px);
  RequirePositive("search_sigma", search_sigma);
  RequireAtLeast("search_min_radius_px", search_min_radius_px, 0.0);
  RequireAtLeast("search_max_radius_px", search_max_radius_px, search_min_radius_px);
  RequireInRange("max_hamming_distance", max_hamming_distance, 0, 256);
  RequirePositive("gate_chi2", gate_chi2);
  RequireAtLeast("huber_sigma", huber_sigma, 0.0);
  RequireAtLeast("consensus_chi2", consensus_chi2, 0.0);
  RequireAtLeast("max_misses", max_misses, 0);
  RequireAtLeast("max_depth_feature_age_frames", max_depth_feature_age_frames, 0);
  RequireAtLeast("min_spacing_px", min_spacing_px, 0.0);
  RequireAtLeast("image_margin_px", image_margin_px, 0.0);
  RequireAtLeast("bearing_random_walk", bearing_random_walk, 0.0);
  RequireAtLeast("inverse_depth_random_walk", inverse_depth_random_walk, 0.0);
}

void FilterDepthConfig::Validate() const {
  RequirePositive("min_depth_m", min_depth_m);
  if (!(max_depth_m > min_depth_m)) {
    throw ConfigError("max_depth_m", "must be > min_depth_m (" + FormatValue(min_depth_m) +
                                         "), got " + FormatValue(max_depth_m));
  }
  RequirePositive("subpixel_px", subpixel_px);
  RequirePositive("baseline_m", baseline_m);
  RequirePositive("focal_px", focal_px);
  RequirePositive("prior_inverse_depth", prior_inverse_depth);
  RequirePositive("prior_inverse_depth_sigma", prior_inverse_depth_sigma);
  RequireAtLeast("median_max_relative_sigma", median_max_relative_sigma, 0.0);
  RequireAtLeast("update_extra_sigma_m", update_extra_sigma_m, 0.0);
  RequirePositive("update_gate_chi2", update_gate_chi2);
  RequireAtLeast("edge_sigma_fraction", edge_sigma_fraction, 0.0);
}

void FilterShutterConfig::Validate() const {
  RequireInRange("row_readout_s", row_readout_s, 0.0, 1.0e-3);
  RequireInRange("exposure_s", exposure_s, 0.0, 1.0);
}

void FilterInitConfig::Validate() const {
  RequirePositive("static_duration_s", static_duration_s);
  RequirePositive("max_gyro_std", max_gyro_std);
  RequirePositive("max_accel_std", max_accel_std);
  RequirePositive("position_sigma", position_sigma);
  RequirePositive("yaw_sigma", yaw_sigma);
  RequirePositive("roll_pitch_sigma", roll_pitch_sigma);
  RequirePositive("velocity_sigma", velocity_sigma);
  RequirePositive("gyro_bias_sigma", gyro_bias_sigma);
  RequirePositive("accel_bias_sigma", accel_bias_sigma);
}

void FilterHealthConfig::Validate() const {
  RequireAtLeast("max_gating_failure_frames", max_gating_failure_frames, 1);
  RequirePositive("max_velocity_sigma", max_velocity_sigma);
  RequirePositive("max_roll_pitch_sigma", max_roll_pitch_sigma);
  RequirePositive("max_speed", max_speed);
}

void FilterConfig::Validate() const {
  RequireInRange("gravity", gravity, 9.0, 10.5);
  ValidateNested("imu_noise", imu_noise);
  ValidateNested("extrinsics", extrinsics);
  ValidateNested("features", features);
  ValidateNested("depth", depth);
  ValidateNested("shutter", shutter);
  ValidateNested("init", init);
  ValidateNested("health", health);
}

}  // namespace dve
