#include "estimator/features/matching.h"

#include <gtest/gtest.h>

namespace dve {
namespace {

Feature At(double u, double v, const std::string& bits) {
  Feature f;
  f.uv_px = {u, v};
  f.descriptor = Descriptor256(bits);
  return f;
}

TEST(MatchFeaturesTest, NearestWithinMaxDistance) {
  const FeatureList query = {At(10, 10, "1111"), At(20, 20, "11110000")};
  const FeatureList train = {At(100, 100, "0111"), At(50, 50, "1111"), At(60, 60, "11111111")};
  DescriptorMatchConfig config;
  config.cross_check = false;
  config.max_distance = 4;
  const auto matches = MatchFeatures(query, train, config);
  ASSERT_EQ(matches.size(), 2u);
  EXPECT_EQ(matches[0].train, 1);
  EXPECT_EQ(matches[0].distance, 0);
  // "11110000" differs from "11111111" in 4 bits and from "0111" / "1111" in more.
  EXPECT_EQ(matches[1].train, 2);
  EXPECT_EQ(matches[1].distance, 4);
  config.max_distance = 0;
  EXPECT_EQ(MatchFeatures(query, train, config).size(), 1u);
}

TEST(MatchFeaturesTest, SearchWindowRestrictsCandidates) {
  const FeatureList query = {At(10, 10, "1111")};
  const FeatureList train = {At(50, 50, "1111"), At(200, 100, "0111")};
  DescriptorMatchConfig config;
  SearchWindow window;
  window.center_px = {195, 105};
  window.half_size_px = {10, 10};
  const auto matches = MatchFeatures(query, train, config, {window});
  ASSERT_EQ(matches.size(), 1u);
  EXPECT_EQ(matches[0].train, 1);  // the exact descriptor is outside the window
  EXPECT_EQ(matches[0].distance, 1);
  window.half_size_px = {2, 2};  // nothing inside
  EXPECT_TRUE(MatchFeatures(query, train, config, {window}).empty());
  // No window for this query: all candidates.
  EXPECT_EQ(MatchFeatures(query, train, config, {std::nullopt})[0].train, 0);
}

TEST(MatchFeaturesTest, RatioTestRejectsAmbiguousMatches) {
  const FeatureList query = {At(0, 0, "11111111")};
  const FeatureList train = {At(0, 0, "01111111"), At(0, 0, "00111111")};
  DescriptorMatchConfig config;
  config.ratio = 0.6;  // best 1, second 2: 1 < 1.2 accepted
  EXPECT_EQ(MatchFeatures(query, train, config).size(), 1u);
  config.ratio = 0.5;  // 1 < 1.0 fails
  EXPECT_TRUE(MatchFeatures(query, train, config).empty());
}

TEST(MatchFeaturesTest, CrossCheckKeepsMutualNearest) {
  const FeatureList query = {At(0, 0, "1111"), At(0, 0, "0111")};
  const FeatureList train = {At(0, 0, "0111")};
  DescriptorMatchConfig config;
  config.cross_check = false;
  EXPECT_EQ(MatchFeatures(query, train, config).size(), 2u);  // both pick the only train
  config.cross_check = true;
  const auto mutual = MatchFeatures(query, train, config);
  ASSERT_EQ(mutual.size(), 1u);
  EXPECT_EQ(mutual[0].query, 1);
}

}  // namespace
}  // namespace dve
