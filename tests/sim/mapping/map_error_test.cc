#include "sim/mapping/map_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace dve::mapping {
namespace {

TEST(MapErrorTest, NearestDistancesAreExact) {
  const std::vector<Eigen::Vector3d> target = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
  const std::vector<double> d =
      NearestDistances({{0.1, 0, 0}, {1, 0, 0.3}, {0, 2.5, 0}, {5, 0, 0}}, target);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_DOUBLE_EQ(d[0], 0.1);
  EXPECT_DOUBLE_EQ(d[1], 0.3);
  EXPECT_DOUBLE_EQ(d[2], 0.5);
  EXPECT_DOUBLE_EQ(d[3], 4.0);
}

TEST(MapErrorTest, NearestDistanceToAnEmptyMapIsInfinite) {
  const std::vector<double> d = NearestDistances({{0, 0, 0}}, {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(std::isinf(d[0]));
}

TEST(MapErrorTest, StatisticsFollowNumpy) {
  // numpy: mean 0.55, median 0.55, percentile(q=90) = 0.91 for 0.1, 0.2, ..., 1.0.
  std::vector<double> d;
  for (int i = 10; i >= 1; --i) d.push_back(0.1 * i);
  const DistanceStatistics s = SummarizeDistances(d, 0.05);
  EXPECT_EQ(s.count, 10u);
  EXPECT_NEAR(s.mean_m, 0.55, 1e-12);
  EXPECT_NEAR(s.median_m, 0.55, 1e-12);
  EXPECT_NEAR(s.p90_m, 0.91, 1e-12);
  EXPECT_NEAR(s.max_m, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.within_2_voxels, 0.1);  // only 0.1 <= 2 x 0.05
}

TEST(MapErrorTest, TwoVoxelsInFloatCoordinatesCountAsWithinTwoVoxels) {
  // 0.05f + 0.05f apart in float is 0.10000000149 m.
  const double two_voxels_in_float = static_cast<double>(0.05f) * 2.0;
  EXPECT_GT(two_voxels_in_float, 0.1);
  EXPECT_DOUBLE_EQ(SummarizeDistances({two_voxels_in_float, 0.1001}, 0.05).within_2_voxels, 0.5);
}

TEST(MapErrorTest, TheTwoDirectionsSeparateAccuracyFromCompleteness) {
  // The estimate maps half of a reference line (points 4 cm apart) exactly and adds one stray voxel 1 m off.
  std::vector<Eigen::Vector3d> reference, estimate;
  for (int i = 0; i < 20; ++i) {
    reference.emplace_back(0.04 * i, 0, 0);
    if (i < 10) estimate.emplace_back(0.04 * i, 0, 0);
  }
  estimate.emplace_back(0, 0, 1.0);
  const MapComparison c = CompareMaps(estimate, reference, 0.05);
  EXPECT_EQ(c.metrics.estimate_voxels, 11u);
  EXPECT_EQ(c.metrics.reference_voxels, 20u);
  EXPECT_DOUBLE_EQ(c.metrics.accuracy.median_m, 0.0);
  EXPECT_DOUBLE_EQ(c.metrics.accuracy.max_m, 1.0);
  EXPECT_DOUBLE_EQ(c.metrics.accuracy.within_2_voxels, 10.0 / 11.0);
  // Reference points 10..19 are 0.04..0.40 m from the last mapped one (0.36 m); 0.04 and 0.08
  // are within 2 voxels (0.10 m), 0.12 is not.
  EXPECT_NEAR(c.metrics.completeness.max_m, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(c.metrics.completeness.within_2_voxels, 12.0 / 20.0);
  ASSERT_EQ(c.estimate_error_m.size(), 11u);
  EXPECT_DOUBLE_EQ(c.estimate_error_m.back(), 1.0);
}

}  // namespace
}  // namespace dve::mapping
