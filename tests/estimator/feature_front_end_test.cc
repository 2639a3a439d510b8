// FeatureFrontEnd: the FeatureExtractor behind the estimator's FrontEnd interface.
#include "estimator/feature_front_end.h"

#include <gtest/gtest.h>

#include "estimator/estimator.h"
#include "tools/dve/synthetic_rgbd.h"

namespace dve {
namespace {

// The synthetic box-on-the-floor scene of the feature tests, lit.
RgbdFrame Scene() {
  testing::SyntheticWorld world;
  world.light = 1.0;
  RgbdFrame frame = testing::RenderSynthetic(
      world, testing::LookPose({0.35, 0.1, 1.0}, Eigen::Vector3d(-0.12, 1.0, -0.3), 0.0));
  frame.t = SecondsToNs(1.0);
  return frame;
}

TEST(FeatureFrontEndTest, DetectsWhatTheExtractorExtracts) {
  const FeaturesConfig config;
  const RgbdFrame frame = Scene();
  FeatureExtractor extractor(config);
  const FeatureList expected = extractor.Extract(frame);
  FeatureFrontEnd front_end(config);
  const FeatureList got = front_end.Detect(frame);
  ASSERT_GT(expected.size(), 10u);  // the lit scene has texture and depth edges
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].uv_px, expected[i].uv_px);
    EXPECT_EQ(got[i].descriptor, expected[i].descriptor);
  }
  const FrontEndReport& r = front_end.last_report();
  EXPECT_EQ(r.visual_count + r.depth_count + r.multimodal_count, static_cast<int>(got.size()));
}

TEST(FeatureFrontEndTest, FeedsTheEstimator) {
  FilterConfig filter;
  Estimator estimator(filter, std::make_unique<FeatureFrontEnd>(FeaturesConfig{}));
  StateEstimate start;
  start.status = EstimatorStatus::kTracking;
  start.covariance = Eigen::Matrix<double, kNavErrorDim, kNavErrorDim>::Identity() * 1e-4;
  estimator.InitializeFromState(start);
  ImuSample imu;
  imu.t = SecondsToNs(1.0);
  imu.f_I = Eigen::Vector3d(0.0, 0.0, filter.gravity);
  estimator.AddImu(imu);
  const RgbdFrame frame = Scene();
  const EstimatorUpdateReport report = estimator.AddRgbd(frame);
  // Every detection of the front end reaches the filter's report.
  EXPECT_EQ(report.frame.detected.Total(),
            static_cast<int>(FeatureExtractor(FeaturesConfig{}).Extract(frame).size()));
  EXPECT_GT(report.frame.initialised.Total(), 0);  // an empty state takes new features
}

}  // namespace
}  // namespace dve
