#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario/scenario_yaml.h"
#include "tests/test_utilities/scenario_errors.h"

// The `estimator` section of a scenario: one case per validation message of EstimatorConfig
// (estimator/estimator_config.h, estimator/features/features_config.h), each naming file, line,
// key path and value.
namespace dve {
namespace {

using ::testing::HasSubstr;

using testing::ScenarioLoadError;

TEST(EstimatorConfigTest, DefaultsAreValid) {
  EXPECT_NO_THROW(LoadScenarioYaml("estimator:\n  features:\n    selection:\n      gamma: 0.5\n",
                                   "ok.yaml"));
  EXPECT_DOUBLE_EQ(LoadScenarioYaml("name: a\n", "ok.yaml").estimator.features.selection.gamma,
                   0.5);
}

TEST(EstimatorConfigTest, PixelVisualTestIsAccepted) {
  const Scenario s = LoadScenarioYaml(
      "estimator:\n  features:\n    brand:\n      visual_test: pixel\n", "ok.yaml");
  EXPECT_EQ(s.estimator.features.brand.visual_test, "pixel");
}

struct ValidationCase {
  const char* yaml;
  const char* expected;
};

class EstimatorValidationTest : public ::testing::TestWithParam<ValidationCase> {};

TEST_P(EstimatorValidationTest, MessageNamesLineKeyAndValue) {
  EXPECT_THAT(ScenarioLoadError(GetParam().yaml), HasSubstr(GetParam().expected));
}

INSTANTIATE_TEST_SUITE_P(
    EveryMessage, EstimatorValidationTest,
    ::testing::Values(
        // estimator.filter: its messages are tested in filter_config_test; one here shows
        // the scenario names them with file, line and the full key path.
        ValidationCase{"estimator:\n  filter:\n    features:\n      gate_chi2: 0\n",
                       "bad.yaml:4: estimator.filter.features.gate_chi2: must be > 0, got 0"},
        ValidationCase{"estimator:\n  features:\n    visual:\n      max_keypoints: 0\n",
                       "bad.yaml:4: estimator.features.visual.max_keypoints: must be in [1, 100000], got 0"},
        ValidationCase{"estimator:\n  features:\n    visual:\n      pyramid_levels: 17\n",
                       "bad.yaml:4: estimator.features.visual.pyramid_levels: must be in [1, 16], got 17"},
        ValidationCase{"estimator:\n  features:\n    visual:\n      pyramid_scale: 1\n",
                       "bad.yaml:4: estimator.features.visual.pyramid_scale: must be in [1.01, 4], got 1"},
        ValidationCase{"estimator:\n  features:\n    visual:\n      fast_threshold: 0\n",
                       "bad.yaml:4: estimator.features.visual.fast_threshold: must be in [1, 254], got 0"},
        ValidationCase{"estimator:\n  features:\n    visual:\n      orb_edge_threshold: 2\n",
                       "bad.yaml:4: estimator.features.visual.orb_edge_threshold: must be in [3, 200], got 2"},
        ValidationCase{"estimator:\n  features:\n    visual:\n      min_harris_score: -1e-3\n",
                       "bad.yaml:4: estimator.features.visual.min_harris_score: must be >= 0, got -0.001"},
        ValidationCase{"estimator:\n  features:\n    depth:\n      fill_min_neighbours: 0\n",
                       "bad.yaml:4: estimator.features.depth.fill_min_neighbours: must be in [1, 8], got 0"},
        ValidationCase{"estimator:\n  features:\n    match:\n      template_noise_factor: -1\n",
                       "bad.yaml:4: estimator.features.match.template_noise_factor: must be >= 0, got -1"},
        ValidationCase{"estimator:\n  features:\n    match:\n      search_coarse_beyond_px: -1\n",
                       "bad.yaml:4: estimator.features.match.search_coarse_beyond_px: must be >= 0, got -1"},
        ValidationCase{"estimator:\n  features:\n    depth:\n      keypoint_depth: nearest\n",
                       "bad.yaml:4: estimator.features.depth.keypoint_depth: must be one of {pixel, foreground}, got 'nearest'"},
        ValidationCase{"estimator:\n  features:\n    depth:\n      keypoint_depth_radius_px: 8\n",
                       "bad.yaml:4: estimator.features.depth.keypoint_depth_radius_px: must be in [1, 7], got 8"},
        ValidationCase{"estimator:\n  filter:\n    depth:\n      edge_sigma_fraction: -0.1\n",
                       "bad.yaml:4: estimator.filter.depth.edge_sigma_fraction: must be >= 0, got -0.1"},
        ValidationCase{"estimator:\n  filter:\n    features:\n      depth_pixel_noise_px: 0\n",
                       "bad.yaml:4: estimator.filter.features.depth_pixel_noise_px: must be > 0, got 0"},
        ValidationCase{"estimator:\n  features:\n    depth:\n      laplacian_neighbours: 6\n",
                       "bad.yaml:4: estimator.features.depth.laplacian_neighbours: must be 4 or 8, got 6"},
        ValidationCase{"estimator:\n  features:\n    depth:\n      stereo_focal_px: 0\n",
                       "bad.yaml:4: estimator.features.depth.stereo_focal_px: must be > 0, got 0"},
        ValidationCase{"estimator:\n  features:\n    depth:\n      stereo_baseline_m: -0.05\n",
                       "bad.yaml:4: estimator.features.depth.stereo_baseline_m: must be > 0, got -0.05"},
        ValidationCase{"estimator:\n  features:\n    depth:\n      stereo_subpixel_px: -0.1\n",
                       "bad.yaml:4: estimator.features.depth.stereo_subpixel_px: must be >= 0, got -0.1"},
        ValidationCase{"estimator:\n  features:\n    depth:\n      nms_radius_px: 0\n",
                       "bad.yaml:4: estimator.features.depth.nms_radius_px: must be in [1, 50], got 0"},
        ValidationCase{"estimator:\n  features:\n    depth:\n      min_gradient_angle_deg: -1\n",
                       "bad.yaml:4: estimator.features.depth.min_gradient_angle_deg: must be in [0, 90], got -1"},
        ValidationCase{"estimator:\n  features:\n    depth:\n      max_gradient_angle_deg: 20\n",
                       "bad.yaml:4: estimator.features.depth.max_gradient_angle_deg: must be in [30, 90], got 20"},
        ValidationCase{"estimator:\n  features:\n    selection:\n      gamma: 1.5\n",
                       "bad.yaml:4: estimator.features.selection.gamma: must be in [0, 1], got 1.5"},
        ValidationCase{"estimator:\n  features:\n    selection:\n      s_sat: 0\n",
                       "bad.yaml:4: estimator.features.selection.s_sat: must be > 0, got 0"},
        ValidationCase{"estimator:\n  features:\n    selection:\n      target_count: 0\n",
                       "bad.yaml:4: estimator.features.selection.target_count: must be in [1, 100000], got 0"},
        ValidationCase{"estimator:\n  features:\n    selection:\n      min_spacing_px: 0\n",
                       "bad.yaml:4: estimator.features.selection.min_spacing_px: must be > 0, got 0"},
        ValidationCase{"estimator:\n  features:\n    selection:\n      max_spacing_px: 2\n",
                       "bad.yaml:4: estimator.features.selection.max_spacing_px: must be in [4, 10000], got 2"},
        ValidationCase{"estimator:\n  features:\n    selection:\n      border_px: -1\n",
                       "bad.yaml:4: estimator.features.selection.border_px: must be in [0, 1000], got -1"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      visual_test: sum\n",
                       "bad.yaml:4: estimator.features.brand.visual_test: must be one of {patch_mean_dark_noise, patch_mean, pixel}, got 'sum'"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      patch_half_size_px: 8\n",
                       "bad.yaml:4: estimator.features.brand.patch_half_size_px: must be in [0, 7], got 8"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      dark_noise_intensity: 300\n",
                       "bad.yaml:4: estimator.features.brand.dark_noise_intensity: must be in [0, 255], got 300"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      normal_angle_deg: 190\n",
                       "bad.yaml:4: estimator.features.brand.normal_angle_deg: must be in [0, 180], got 190"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      depth_smoothing_half_size_px: -1\n",
                       "bad.yaml:4: estimator.features.brand.depth_smoothing_half_size_px: must be in [0, 20], got -1"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      normal_step_px: 0\n",
                       "bad.yaml:4: estimator.features.brand.normal_step_px: must be in [1, 20], got 0"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      scale_min: 0\n",
                       "bad.yaml:4: estimator.features.brand.scale_min: must be > 0, got 0"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      scale_offset: .inf\n",
                       "bad.yaml:4: estimator.features.brand.scale_offset: must be finite, got inf"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      scale_slope_per_m: -0.4\n",
                       "bad.yaml:4: estimator.features.brand.scale_slope_per_m: must be >= 0, got -0.4"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      scale_depth_floor_m: -2\n",
                       "bad.yaml:4: estimator.features.brand.scale_depth_floor_m: must be >= 0, got -2"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      scale_divisor: 0\n",
                       "bad.yaml:4: estimator.features.brand.scale_divisor: must be > 0, got 0"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      orientation_radius_px: 0\n",
                       "bad.yaml:4: estimator.features.brand.orientation_radius_px: must be in [1, 100], got 0"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      orientation_depth_weight: -1\n",
                       "bad.yaml:4: estimator.features.brand.orientation_depth_weight: must be >= 0, got -1"},
        ValidationCase{"estimator:\n  features:\n    brand:\n      orientation_max_depth_offset_m: 0\n",
                       "bad.yaml:4: estimator.features.brand.orientation_max_depth_offset_m: must be > 0, got 0"},
        ValidationCase{"estimator:\n  features:\n    match:\n      search_grid_step_px: 0\n",
                       "bad.yaml:4: estimator.features.match.search_grid_step_px: must be in [1, 8], got 0"},
        ValidationCase{"estimator:\n  features:\n    match:\n      search_ratio: 1.5\n",
                       "bad.yaml:4: estimator.features.match.search_ratio: must be in [0.01, 1], got 1.5"},
        ValidationCase{"estimator:\n  features:\n    match:\n      search_exclusion_px: -1\n",
                       "bad.yaml:4: estimator.features.match.search_exclusion_px: must be >= 0, got -1"},
        ValidationCase{"estimator:\n  features:\n    match:\n      search_min_bits: 300\n",
                       "bad.yaml:4: estimator.features.match.search_min_bits: must be in [0, 256], got 300"}));

}  // namespace
}  // namespace dve
