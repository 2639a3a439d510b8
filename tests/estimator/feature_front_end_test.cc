// FeatureFrontEnd: the FeatureExtractor behind the estimator's FrontEnd interface.
#include "estimator/feature_front_end.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include <opencv2/core.hpp>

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

// Detect gives the extractor's keypoints undescribed; the search describes any of them
// exactly as Extract does.
TEST(FeatureFrontEndTest, DetectsWhatTheExtractorExtractsAndDescribesOnDemand) {
  const FeaturesConfig config;
  const RgbdFrame frame = Scene();
  FeatureExtractor extractor(config);
  const FeatureList expected = extractor.Extract(frame);
  FeatureFrontEnd front_end(config);
  const FeatureList got = front_end.Detect(frame);
  ASSERT_GT(expected.size(), 10u);  // the lit scene has texture and depth edges
  ASSERT_EQ(got.size(), expected.size());
  ASSERT_NE(front_end.Search(), nullptr);
  int with_bits = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].uv_px, expected[i].uv_px);
    EXPECT_EQ(got[i].modality, expected[i].modality);
    EXPECT_EQ(got[i].score, expected[i].score);
    EXPECT_TRUE(got[i].descriptor.none());  // not described yet
    const Feature described = front_end.Search()->DescribeKeypoint(got[i]);
    EXPECT_EQ(described.descriptor, expected[i].descriptor);
    EXPECT_EQ(described.angle_rad, expected[i].angle_rad);
    EXPECT_EQ(described.depth_m, expected[i].depth_m);
    EXPECT_EQ(described.depth_edge_step_m, expected[i].depth_edge_step_m);
    for (size_t k = 0; k < described.depth_template.size(); ++k) {
      const float a = described.depth_template[k], b = expected[i].depth_template[k];
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << i << " " << k;
    }
    with_bits += expected[i].descriptor.any();
  }
  EXPECT_GT(with_bits, 10);  // the comparison covered real descriptors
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

namespace dve {
namespace {

// Where pixel uv of a frame at X_WC_a (with its planar depth z) lands in a frame at X_WC_b.
Eigen::Vector2d Transfer(const Eigen::Vector2d& uv, double z, const Eigen::Isometry3d& X_WC_a,
                         const Eigen::Isometry3d& X_WC_b, const CameraIntrinsics& k) {
  const Eigen::Vector3d p_a((uv.x() - k.cx) / k.fx * z, (uv.y() - k.cy) / k.fy * z, z);
  const Eigen::Vector3d p_b = X_WC_b.inverse() * (X_WC_a * p_a);
  return {k.fx * p_b.x() / p_b.z() + k.cx, k.fy * p_b.y() / p_b.z() + k.cy};
}

SearchQuery QueryAround(const Feature& tracked, const Eigen::Vector2d& predicted_px,
                        double sigma_px) {
  SearchQuery query;
  query.center_px = predicted_px;
  query.S_inv = Eigen::Matrix2d::Identity() / (sigma_px * sigma_px);
  query.descriptor = tracked.descriptor;
  query.angle_rad = tracked.angle_rad;
  return query;
}

// Two frames of the lit synthetic scene, the camera 4.5 cm and a little yaw apart.
struct FramePair {
  Eigen::Isometry3d X_a, X_b;
  RgbdFrame a, b;
};
FramePair LitFramePair() {
  testing::SyntheticWorld world;
  world.light = 1.0;
  FramePair pair;
  pair.X_a = testing::LookPose({0.35, 0.1, 1.0}, Eigen::Vector3d(-0.12, 1.0, -0.3), 0.0);
  pair.X_b = testing::LookPose({0.39, 0.12, 1.01}, Eigen::Vector3d(-0.14, 1.0, -0.29), 0.01);
  pair.a = testing::RenderSynthetic(world, pair.X_a);
  pair.b = testing::RenderSynthetic(world, pair.X_b);
  return pair;
}

TEST(GuidedSearchTest, FindsTrackedFeaturesNextFrameFromAnOffsetPrediction) {
  const auto [X_a, X_b, a, b] = LitFramePair();
  FeatureExtractor extractor(FeaturesConfig{});
  const FeatureList tracked = extractor.Extract(a);
  extractor.Extract(b);  // the frame the searches run in
  int searched = 0, found = 0, correct = 0;
  for (const Feature& f : tracked) {
    if (!(f.depth_m > 0.0)) continue;
    const Eigen::Vector2d truth = Transfer(f.uv_px, f.depth_m, X_a, X_b, a.intrinsics);
    if (truth.x() < 40 || truth.y() < 40 || truth.x() > 600 || truth.y() > 440) continue;
    ++searched;
    // The prediction is 2.5 px off; the window (4 sigma of 2 px) still holds the truth.
    const auto match = extractor.Search(QueryAround(f, truth + Eigen::Vector2d(2.0, -1.5), 2.0));
    if (!match) continue;
    ++found;
    correct += (match->uv_px - truth).norm() <= 1.5;
  }
  ASSERT_GE(searched, 20);
  EXPECT_GE(found, searched / 2);
  // Measured: 82 of 92 within 1.5 px; the rest lie 1.8-5.3 px off, along edges.
  EXPECT_GE(correct, 0.85 * found);
}

// A wide window (4 sigma of 4 px, 5.8 px off) is searched coarse to fine: it finds what the
// whole step grid finds, as often and as close to the truth. Measured: 93 of 95 found either
// way, all at the same pixel, 82 within 1.5 px of the truth; without the step grid around the
// two best coarse pixels, 63 at the same pixel.
TEST(GuidedSearchTest, ACoarseToFineSearchOfAWideWindowFindsWhatTheWholeGridFinds) {
  const auto [X_a, X_b, a, b] = LitFramePair();
  FeaturesConfig whole_config;
  whole_config.match.search_coarse_beyond_px = 1000;
  FeatureExtractor coarse(FeaturesConfig{}), whole(whole_config);
  const FeatureList tracked = coarse.Extract(a);
  coarse.Extract(b);
  whole.Extract(b);
  int searched = 0, found_coarse = 0, found_whole = 0, same = 0, correct_coarse = 0,
      correct_whole = 0;
  for (const Feature& f : tracked) {
    if (!(f.depth_m > 0.0)) continue;
    const Eigen::Vector2d truth = Transfer(f.uv_px, f.depth_m, X_a, X_b, a.intrinsics);
    if (truth.x() < 40 || truth.y() < 40 || truth.x() > 600 || truth.y() > 440) continue;
    ++searched;
    const SearchQuery query = QueryAround(f, truth + Eigen::Vector2d(5.0, -3.0), 4.0);
    const auto by_coarse = coarse.Search(query);
    const auto by_whole = whole.Search(query);
    found_coarse += by_coarse.has_value();
    found_whole += by_whole.has_value();
    if (by_coarse) correct_coarse += (by_coarse->uv_px - truth).norm() <= 1.5;
    if (by_whole) correct_whole += (by_whole->uv_px - truth).norm() <= 1.5;
    same += by_coarse && by_whole && by_coarse->uv_px == by_whole->uv_px;
  }
  ASSERT_GE(searched, 20);
  ASSERT_GE(found_whole, searched / 3);
  EXPECT_GE(same, 0.85 * found_whole);
  EXPECT_GE(found_coarse, 0.85 * found_whole);
  EXPECT_GE(correct_coarse, 0.85 * correct_whole);
}

// A box 4 m away in front of a wall at 6 m, flat grey (no descriptor bits), with the D435's
// noise added to every pixel: sigma_z = 6.7 cm on the box.
RgbdFrame NoisyBoxFrame(std::uint64_t seed, const DepthScoreConfig& depth_config) {
  RgbdFrame frame;
  frame.color = cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  frame.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(6.0f));
  frame.depth(cv::Rect(300, 200, 100, 100)).setTo(4.0f);
  cv::RNG rng(seed);
  for (int v = 0; v < frame.depth.rows; ++v) {
    for (int u = 0; u < frame.depth.cols; ++u) {
      float& z = frame.depth.at<float>(v, u);
      z += static_cast<float>(rng.gaussian(depth_config.DepthError(z)));
    }
  }
  return frame;
}

TEST(GuidedSearchTest, DepthShapeMatchesAllowForTheD435NoiseAtTheirDepth) {
  // The tracked point lies 4 px inside the box's corner, so most of its template is on the box
  // and carries its noise: two noisy templates differ by about 6 cm there, twice the fixed
  // 3 cm limit.
  const Eigen::Vector2d corner_inside(304, 204);
  for (const double noise_factor : {0.0, 1.5}) {
    FeaturesConfig config;
    config.match.template_noise_factor = noise_factor;
    FeatureExtractor extractor(config);
    const Feature tracked = extractor.DescribeAt(NoisyBoxFrame(1, config.depth), {corner_inside})[0];
    extractor.DescribeAt(NoisyBoxFrame(2, config.depth), {});
    SearchQuery query = QueryAround(tracked, corner_inside + Eigen::Vector2d(2.0, 1.0), 3.0);
    query.by_depth_shape = true;
    query.depth_template = tracked.depth_template;
    const auto match = extractor.Search(query);
    if (noise_factor == 0.0) {
      EXPECT_FALSE(match.has_value());
    } else {
      ASSERT_TRUE(match.has_value());
      EXPECT_LE((match->uv_px - corner_inside).norm(), 1.5);
    }
  }
}

// The spread of a depth-shape match on the noisy box: long along a straight edge, where the
// shape repeats, short at a corner, where it does not (measured: 1.4 px^2 across the edge and
// 166 px^2 along it, 7.9 px^2 in all at the corner).
TEST(GuidedSearchTest, ADepthShapeMatchSpreadsAlongAnEdgeNotAtACorner) {
  FeaturesConfig config;
  config.match.template_noise_factor = 1.5;
  config.match.spread_margin_sigma = 0.3;
  // Templates relative to the foreground's median: relative to the single noisy pixel, every
  // candidate's template shifts by its own pixel's noise, and the match then spreads across
  // the edge as well (measured: 26 px^2 across, 42 px^2 along).
  config.depth.keypoint_depth = "foreground";
  FeatureExtractor extractor(config);
  const Eigen::Vector2d corner(300, 200), left_edge(300, 250);
  const FeatureList tracked =
      extractor.DescribeAt(NoisyBoxFrame(1, config.depth), {corner, left_edge});
  extractor.DescribeAt(NoisyBoxFrame(2, config.depth), {});
  const auto search = [&](const Feature& f, const Eigen::Vector2d& truth) {
    SearchQuery query = QueryAround(f, truth + Eigen::Vector2d(1.0, 1.0), 4.0);
    query.by_depth_shape = true;
    query.depth_template = f.depth_template;
    return extractor.Search(query);
  };
  const auto at_corner = search(tracked[0], corner);
  const auto on_edge = search(tracked[1], left_edge);
  ASSERT_TRUE(at_corner.has_value());
  ASSERT_TRUE(on_edge.has_value());
  const Eigen::Matrix2d& c = at_corner->match_spread_px2;
  const Eigen::Matrix2d& e = on_edge->match_spread_px2;
  // The edge is vertical: its spread runs along v, many times what it has across.
  EXPECT_GT(e(1, 1), 30.0 * e(0, 0));
  EXPECT_GT(e(1, 1), 50.0);
  EXPECT_LT(c.trace(), 0.1 * e(1, 1));
  EXPECT_LE(std::abs(on_edge->uv_px.x() - left_edge.x()), 1.0);
  // Off: the paper's search and its ratio test.
  FeaturesConfig paper_config;
  paper_config.match.spread_margin_sigma = 0.0;
  FeatureExtractor paper(paper_config);
  paper.DescribeAt(NoisyBoxFrame(2, config.depth), {});
  SearchQuery query = QueryAround(tracked[0], corner, 4.0);
  query.by_depth_shape = true;
  query.depth_template = tracked[0].depth_template;
  const auto plain = paper.Search(query);
  ASSERT_TRUE(plain.has_value());
  EXPECT_EQ(plain->match_spread_px2, Eigen::Matrix2d::Zero());
}

TEST(GuidedSearchTest, RefusesDescriptorsWithoutContentAndAmbiguousWindows) {
  RgbdFrame flat;
  flat.color = cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  flat.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(2.0f));
  FeaturesConfig paper_config;
  paper_config.match.spread_margin_sigma = 0.0;
  FeatureExtractor extractor(paper_config);
  extractor.Extract(flat);
  Feature empty;  // no bits set: it would match every pixel of a flat wall
  EXPECT_FALSE(extractor.Search(QueryAround(empty, {320, 240}, 2.0)).has_value());
  // With the spread (the default) the depth shape matches anywhere on the wall, and the match
  // says so: it spreads over the whole window (radius 8 px, 16 px^2 a side), so it carries
  // almost no weight in the filter.
  FeatureExtractor spread(FeaturesConfig{});
  spread.Extract(flat);
  const auto anywhere = spread.Search(QueryAround(empty, {320, 240}, 2.0));
  ASSERT_TRUE(anywhere.has_value());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> axes(anywhere->match_spread_px2);
  EXPECT_GT(axes.eigenvalues().minCoeff(), 10.0);
  Feature some;
  for (int i = 0; i < 64; ++i) some.descriptor.set(4 * i);
  // Every pixel of the flat frame is equally far from it: nothing is distinct.
  EXPECT_FALSE(extractor.Search(QueryAround(some, {320, 240}, 2.0)).has_value());
}

}  // namespace
}  // namespace dve
