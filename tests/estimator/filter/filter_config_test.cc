// One test per validation message of FilterConfig: each names the full key path and the value.
#include "estimator/filter/filter_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace dve {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void ExpectMessage(const std::function<void(FilterConfig&)>& change, const std::string& message) {
  FilterConfig config;
  change(config);
  EXPECT_THAT([&] { config.Validate(); }, ThrowsMessage<ConfigError>(HasSubstr(message)));
}

TEST(FilterConfigTest, DefaultsAreValid) { EXPECT_NO_THROW(FilterConfig{}.Validate()); }

TEST(FilterConfigTest, Gravity) {
  ExpectMessage([](FilterConfig& c) { c.gravity = 0.0; }, "gravity: must be in [9, 10.5], got 0");
}

TEST(FilterConfigTest, ImuNoise) {
  ExpectMessage([](FilterConfig& c) { c.imu_noise.gyro_noise_density = -1e-5; },
                "imu_noise.gyro_noise_density: must be >= 0, got -1e-05");
  ExpectMessage([](FilterConfig& c) { c.imu_noise.gyro_bias_random_walk = -1; },
                "imu_noise.gyro_bias_random_walk: must be >= 0, got -1");
  ExpectMessage([](FilterConfig& c) { c.imu_noise.accel_noise_density = -2; },
                "imu_noise.accel_noise_density: must be >= 0, got -2");
  ExpectMessage([](FilterConfig& c) { c.imu_noise.accel_bias_random_walk = -3; },
                "imu_noise.accel_bias_random_walk: must be >= 0, got -3");
}

TEST(FilterConfigTest, Extrinsics) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ExpectMessage([&](FilterConfig& c) { c.extrinsics.p_IC_m.y() = nan; },
                "extrinsics.p_IC_m[1]: must be finite, got nan");
  ExpectMessage([&](FilterConfig& c) { c.extrinsics.rpy_IC_deg.x() = nan; },
                "extrinsics.rpy_IC_deg[0]: must be finite, got nan");
  ExpectMessage([&](FilterConfig& c) { c.extrinsics.p_IB_m.z() = nan; },
                "extrinsics.p_IB_m[2]: must be finite, got nan");
  ExpectMessage([&](FilterConfig& c) { c.extrinsics.rpy_IB_deg.z() = nan; },
                "extrinsics.rpy_IB_deg[2]: must be finite, got nan");
}

TEST(FilterConfigTest, Features) {
  ExpectMessage([](FilterConfig& c) { c.features.max_features = 0; },
                "features.max_features: must be in [1, 100], got 0");
  ExpectMessage([](FilterConfig& c) { c.features.pixel_noise_px = 0; },
                "features.pixel_noise_px: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.features.search_sigma = -1; },
                "features.search_sigma: must be > 0, got -1");
  ExpectMessage([](FilterConfig& c) { c.features.search_min_radius_px = -1; },
                "features.search_min_radius_px: must be >= 0, got -1");
  ExpectMessage([](FilterConfig& c) { c.features.search_max_radius_px = 2; },
                "features.search_max_radius_px: must be >= 3, got 2");
  ExpectMessage([](FilterConfig& c) { c.features.max_hamming_distance = 257; },
                "features.max_hamming_distance: must be in [0, 256], got 257");
  ExpectMessage([](FilterConfig& c) { c.features.gate_chi2 = 0; },
                "features.gate_chi2: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.features.consensus_chi2 = -1; },
                "features.consensus_chi2: must be >= 0, got -1");
  ExpectMessage([](FilterConfig& c) { c.features.max_misses = -1; },
                "features.max_misses: must be >= 0, got -1");
  ExpectMessage([](FilterConfig& c) { c.features.max_depth_feature_age_frames = -1; },
                "features.max_depth_feature_age_frames: must be >= 0, got -1");
  ExpectMessage([](FilterConfig& c) { c.features.min_spacing_px = -5; },
                "features.min_spacing_px: must be >= 0, got -5");
  ExpectMessage([](FilterConfig& c) { c.features.image_margin_px = -1; },
                "features.image_margin_px: must be >= 0, got -1");
  ExpectMessage([](FilterConfig& c) { c.features.bearing_random_walk = -1; },
                "features.bearing_random_walk: must be >= 0, got -1");
  ExpectMessage([](FilterConfig& c) { c.features.inverse_depth_random_walk = -1; },
                "features.inverse_depth_random_walk: must be >= 0, got -1");
}

TEST(FilterConfigTest, Depth) {
  ExpectMessage([](FilterConfig& c) { c.depth.min_depth_m = 0; },
                "depth.min_depth_m: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.depth.max_depth_m = 0.1; },
                "depth.max_depth_m: must be > min_depth_m (0.2), got 0.1");
  ExpectMessage([](FilterConfig& c) { c.depth.subpixel_px = 0; },
                "depth.subpixel_px: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.depth.baseline_m = -0.05; },
                "depth.baseline_m: must be > 0, got -0.05");
  ExpectMessage([](FilterConfig& c) { c.depth.prior_inverse_depth = 0; },
                "depth.prior_inverse_depth: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.depth.prior_inverse_depth_sigma = 0; },
                "depth.prior_inverse_depth_sigma: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.depth.median_max_relative_sigma = -0.1; },
                "depth.median_max_relative_sigma: must be >= 0, got -0.1");
  ExpectMessage([](FilterConfig& c) { c.features.huber_sigma = -1.0; },
                "features.huber_sigma: must be >= 0, got -1");
  ExpectMessage([](FilterConfig& c) { c.depth.focal_px = 0.0; },
                "depth.focal_px: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.depth.update_extra_sigma_m = -0.1; },
                "depth.update_extra_sigma_m: must be >= 0, got -0.1");
  ExpectMessage([](FilterConfig& c) { c.depth.update_gate_chi2 = 0; },
                "depth.update_gate_chi2: must be > 0, got 0");
}

TEST(FilterConfigTest, Shutter) {
  ExpectMessage([](FilterConfig& c) { c.shutter.row_readout_s = -1e-5; },
                "shutter.row_readout_s: must be in [0, 0.001], got -1e-05");
  ExpectMessage([](FilterConfig& c) { c.shutter.exposure_s = 2.0; },
                "shutter.exposure_s: must be in [0, 1], got 2");
}

TEST(FilterConfigTest, Init) {
  ExpectMessage([](FilterConfig& c) { c.init.static_duration_s = 0; },
                "init.static_duration_s: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.init.max_gyro_std = 0; },
                "init.max_gyro_std: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.init.max_accel_std = 0; },
                "init.max_accel_std: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.init.position_sigma = 0; },
                "init.position_sigma: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.init.yaw_sigma = 0; },
                "init.yaw_sigma: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.init.roll_pitch_sigma = 0; },
                "init.roll_pitch_sigma: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.init.velocity_sigma = 0; },
                "init.velocity_sigma: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.init.gyro_bias_sigma = 0; },
                "init.gyro_bias_sigma: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.init.accel_bias_sigma = 0; },
                "init.accel_bias_sigma: must be > 0, got 0");
}

TEST(FilterConfigTest, Health) {
  ExpectMessage([](FilterConfig& c) { c.health.max_gating_failure_frames = 0; },
                "health.max_gating_failure_frames: must be >= 1, got 0");
  ExpectMessage([](FilterConfig& c) { c.health.max_velocity_sigma = 0; },
                "health.max_velocity_sigma: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.health.max_roll_pitch_sigma = 0; },
                "health.max_roll_pitch_sigma: must be > 0, got 0");
  ExpectMessage([](FilterConfig& c) { c.health.max_speed = 0; },
                "health.max_speed: must be > 0, got 0");
}

/// Serialize lists every field once, under the key Validate names.
struct KeyCollector {
  std::vector<std::string> keys;
  std::string prefix;
  template <class T>
  void Field(const std::string& key, T& value) {
    if constexpr (std::is_class_v<T> && !std::is_same_v<T, Eigen::Vector3d> &&
                  !std::is_same_v<T, std::string>) {
      const std::string saved = prefix;
      prefix += key + ".";
      value.Serialize(*this);
      prefix = saved;
    } else {
      keys.push_back(prefix + key);
    }
  }
};

TEST(FilterConfigTest, SerializeNamesEveryFieldOnce) {
  FilterConfig config;
  KeyCollector collector;
  config.Serialize(collector);
  std::vector<std::string> sorted = collector.keys;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
  // gravity + imu_noise 4 + extrinsics 4 + features 17 + depth 13 + init 9 + health 4.
  EXPECT_EQ(collector.keys.size(), 55u);
  EXPECT_THAT(collector.keys, ::testing::Contains("features.gate_chi2"));
  EXPECT_THAT(collector.keys, ::testing::Contains("depth.median_max_relative_sigma"));
  EXPECT_THAT(collector.keys, ::testing::Contains("depth.edge_sigma_fraction"));
  EXPECT_THAT(collector.keys, ::testing::Contains("features.depth_pixel_noise_px"));
}

}  // namespace
}  // namespace dve
