// The estimator facade: body-frame output and its Jacobian, start from a given state or a
// static period, input errors, the front-end interface, divergence reporting.
#include "estimator/estimator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "estimator/core/so3.h"
#include "estimator/filter/bearing.h"
#include "estimator/filter/update.h"
#include "sim/random/random_stream.h"
#include "tests/test_utilities/finite_difference.h"

namespace dve {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;
using NavMatrix = Eigen::Matrix<double, kNavErrorDim, kNavErrorDim>;

filter::NavState SomeNav() {
  filter::NavState nav;
  nav.p_WI = {0.5, -1.0, 2.0};
  nav.q_WI = so3::FromRollPitchYaw(0.1, 0.2, -0.7);
  nav.v_I = {0.3, 0.6, -0.2};
  nav.b_g = {0.01, 0.02, -0.01};
  nav.b_a = {0.1, 0.0, -0.1};
  return nav;
}

VectorXd EstimateVector(const BodyEstimate& b, const filter::NavState& nav,
                        const Eigen::Quaterniond& q_ref) {
  VectorXd out(kNavErrorDim);
  out << b.p_WB, so3::BoxMinus(b.q_WB, q_ref), b.v_WB_W, nav.b_g, nav.b_a;
  return out;
}

TEST(EstimatorTest, BodyEstimateJacobianMatchesFiniteDifferences) {
  // 1e-6 relative, as for every Jacobian (tests/estimator/filter/jacobian_test.cc).
  const Eigen::Matrix3d R_IB = so3::FromRollPitchYaw(0.3, -0.2, 0.5).toRotationMatrix();
  const Vector3d p_IB(0.1, -0.05, 0.2), w_m(0.4, -0.3, 0.8);
  const filter::NavState nav = SomeNav();
  const BodyEstimate nominal = BodyFromImu(nav, R_IB, p_IB, w_m);
  const auto f = [&](const VectorXd& dx) -> VectorXd {
    filter::FilterState s(0);
    s.nav = nav;
    filter::ApplyCorrection(dx, s);
    return EstimateVector(BodyFromImu(s.nav, R_IB, p_IB, w_m), s.nav, nominal.q_WB);
  };
  const Eigen::MatrixXd numeric = testing::NumericJacobian(f, VectorXd::Zero(kNavErrorDim));
  EXPECT_LT(testing::RelativeError(nominal.d_nav, numeric), 1e-6);
}

TEST(EstimatorTest, GivenStateComesBackUnchanged) {
  FilterConfig config;
  config.extrinsics.p_IB_m = {0.1, 0.0, -0.05};
  config.extrinsics.rpy_IB_deg = {5.0, -3.0, 10.0};
  Estimator estimator(config);
  EXPECT_EQ(estimator.Estimate().status, EstimatorStatus::kUninitialized);
  StateEstimate s;
  s.t = 1000;
  s.p_WB = {1, 2, 3};
  s.q_WB = so3::FromRollPitchYaw(0.1, -0.1, 2.0);
  s.v_WB_W = {0.5, -0.5, 0.1};
  s.gyro_bias_I = {0.001, 0.002, 0.003};
  s.accel_bias_I = {0.01, 0.02, 0.03};
  NavMatrix L = NavMatrix::Identity() * 0.1;
  for (int r = 1; r < kNavErrorDim; ++r) L(r, r - 1) = 0.02;
  s.covariance = L * L.transpose();
  estimator.InitializeFromState(s);
  const StateEstimate e = estimator.Estimate();
  EXPECT_EQ(e.status, EstimatorStatus::kTracking);
  EXPECT_EQ(e.t, s.t);
  // Round trip through the IMU frame and back: rounding only.
  EXPECT_LT((e.p_WB - s.p_WB).norm(), 1e-12);
  EXPECT_LT(so3::BoxMinus(e.q_WB, s.q_WB).norm(), 1e-12);
  EXPECT_LT((e.v_WB_W - s.v_WB_W).norm(), 1e-12);
  EXPECT_LT((e.covariance - s.covariance).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(EstimatorTest, StartsFromAStaticPeriod) {
  // A tilted IMU at rest with a gyro bias, VN-100 noise at 200 Hz.
  FilterConfig config;
  Estimator estimator(config);
  RandomStream random(5, "test/static");
  const Eigen::Quaterniond q_WI = so3::FromRollPitchYaw(0.05, -0.08, 1.2);
  const Vector3d bias(0.003, -0.002, 0.001);
  const double dt = 0.005;
  const double sigma_w = config.imu_noise.gyro_noise_density / std::sqrt(dt);
  const double sigma_f = config.imu_noise.accel_noise_density / std::sqrt(dt);
  for (int k = 0; k <= 200; ++k) {
    ImuSample s;
    s.t = k * PeriodNs(200.0);
    s.w_WI_I = bias + sigma_w * Vector3d(random.Normal(), random.Normal(), random.Normal());
    s.f_I = q_WI.inverse() * Vector3d(0, 0, 9.81) +
            sigma_f * Vector3d(random.Normal(), random.Normal(), random.Normal());
    EXPECT_EQ(estimator.status(), EstimatorStatus::kUninitialized) << k;
    estimator.AddImu(s);
  }
  ASSERT_EQ(estimator.status(), EstimatorStatus::kTracking);
  const StateEstimate e = estimator.Estimate();
  EXPECT_EQ(e.t, SecondsToNs(1.0));
  const Vector3d rpy = so3::ToRollPitchYaw(e.q_WB);
  // Mean of 201 samples: sigma_f / sqrt(201) / g ~ 1e-4 rad; 1e-3 is ten sigmas.
  EXPECT_NEAR(rpy[0], 0.05, 1e-3);
  EXPECT_NEAR(rpy[1], -0.08, 1e-3);
  EXPECT_NEAR(rpy[2], 0.0, 1e-12);  // yaw is defined as zero
  // Gyro bias from the mean rate: sigma_w / sqrt(201) ~ 6e-5 rad/s; 5e-4 is eight sigmas.
  EXPECT_LT((e.gyro_bias_I - bias).cwiseAbs().maxCoeff(), 5e-4);
  EXPECT_LT(e.p_WB.norm(), 1e-12);
}

TEST(EstimatorTest, WaitsWhileMoving) {
  Estimator estimator{FilterConfig{}};
  for (int k = 0; k <= 400; ++k) {
    ImuSample s;
    s.t = k * PeriodNs(200.0);
    s.w_WI_I = Vector3d(0.0, 0.0, 0.5 * std::sin(0.05 * k));  // turning back and forth
    s.f_I = Vector3d(0, 0, 9.81);
    estimator.AddImu(s);
  }
  EXPECT_EQ(estimator.status(), EstimatorStatus::kUninitialized);
}

TEST(EstimatorTest, RejectsBadInputWithClearErrors) {
  using ::testing::HasSubstr;
  Estimator estimator{FilterConfig{}};
  ImuSample s;
  s.t = 100;
  s.f_I = {0, 0, 9.81};
  estimator.AddImu(s);
  s.t = 50;
  EXPECT_THAT([&] { estimator.AddImu(s); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("older than")));
  s.t = 200;
  s.f_I.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { estimator.AddImu(s); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("non-finite")));
  EXPECT_THAT([&] { estimator.AddRgbd(RgbdFrame{}); },
              ::testing::ThrowsMessage<std::logic_error>(HasSubstr("no front end")));
  FilterConfig bad;
  bad.features.max_features = 0;
  EXPECT_THAT([&] { Estimator e(bad); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("features.max_features")));
}

class FixedFrontEnd : public FrontEnd {
 public:
  explicit FixedFrontEnd(int* calls) : calls_(calls) {}
  FeatureList Detect(const RgbdFrame& frame) override {
    ++*calls_;
    Feature f;
    f.uv_px = {frame.intrinsics.cx, frame.intrinsics.cy};
    f.modality = FeatureModality::kDepth;
    f.depth_m = 2.0;
    return {f};
  }

 private:
  int* calls_;
};

TEST(EstimatorTest, RgbdFramesGoThroughTheFrontEnd) {
  int calls = 0;
  Estimator estimator(FilterConfig{}, std::make_unique<FixedFrontEnd>(&calls));
  StateEstimate start;
  start.covariance = NavMatrix::Identity() * 1e-4;
  estimator.InitializeFromState(start);
  RgbdFrame frame;
  frame.t = 0;
  const EstimatorUpdateReport report = estimator.AddRgbd(frame);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(report.frame.detected[FeatureModality::kDepth], 1);
  EXPECT_EQ(report.frame.initialised[FeatureModality::kDepth], 1);
  EXPECT_EQ(report.frame.depth_initialised, 1);
  EXPECT_EQ(report.frame.tracked_after, 1);
  // rho = 1 / 2 m on the optical axis, with the D435 inverse-depth sigma s / (f B), f the depth
  // imager's focal length (384.2 px), not the colour camera's.
  const filter::FilterState& state = estimator.filter().state();
  EXPECT_DOUBLE_EQ(state.slots[0].x[2], 0.5);
  const double sigma_rho = 0.08 / (384.2 * 0.05);
  EXPECT_NEAR(state.covariance(filter::FeatureIndex(0) + 2, filter::FeatureIndex(0) + 2),
              sigma_rho * sigma_rho, 1e-15);
}

TEST(EstimatorTest, PublishesItsTrackedFeatures) {
  int calls = 0;
  Estimator estimator(FilterConfig{}, std::make_unique<FixedFrontEnd>(&calls));
  EXPECT_TRUE(estimator.TrackedFeatures().empty());  // not started
  StateEstimate start;
  start.covariance = NavMatrix::Identity() * 1e-4;
  estimator.InitializeFromState(start);
  RgbdFrame frame;
  estimator.AddRgbd(frame);
  TrackedFeatureList tracked = estimator.TrackedFeatures();
  ASSERT_EQ(tracked.size(), 1u);
  // The depth feature on the optical axis at 2 m, in the frame it was initialised.
  EXPECT_EQ(tracked[0].id, 0);
  EXPECT_NEAR((tracked[0].bearing_C - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(tracked[0].depth_m, 2.0);
  EXPECT_EQ(tracked[0].modality, FeatureModality::kDepth);
  EXPECT_EQ(tracked[0].age_frames, 0);
  const std::optional<Eigen::Vector2d> uv = tracked[0].Pixel(frame.intrinsics);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR((*uv - Eigen::Vector2d(frame.intrinsics.cx, frame.intrinsics.cy)).norm(), 0.0,
              1e-9);
  // Matched again in the next frame: the same feature, one frame older.
  frame.t = 100'000'000;
  estimator.AddRgbd(frame);
  tracked = estimator.TrackedFeatures();
  ASSERT_EQ(tracked.size(), 1u);
  EXPECT_EQ(tracked[0].id, 0);
  EXPECT_EQ(tracked[0].age_frames, 1);
}

// The covariance block (alpha, beta, rho) of the one feature an estimator takes from
// `feature` at t = 0, started at rest.
Eigen::Matrix3d NewFeatureCovariance(const FilterConfig& config, const Feature& feature) {
  Estimator estimator(config);
  StateEstimate start;
  start.covariance = NavMatrix::Identity() * 1e-4;
  estimator.InitializeFromState(start);
  estimator.AddFeatures(0, {feature}, CameraIntrinsics{});
  EXPECT_EQ(estimator.filter().state().ActiveCount(), 1);
  const int r = filter::FeatureIndex(0);
  return estimator.filter().state().covariance.block<3, 3>(r, r);
}

TEST(EstimatorTest, InitialInverseDepthSigmaFollowsItsSettings) {
  Feature f;
  f.uv_px = {319.5, 239.5};  // on the optical axis: rho = 1 / z
  f.depth_m = 2.0;
  f.depth_edge_step_m = 1.0;  // an occluding edge 1 m behind it
  const double stereo = 0.08 / (384.2 * 0.05);  // D435 sigma of 1/z
  FilterConfig paper;
  paper.depth.edge_sigma_fraction = 0.0;
  EXPECT_NEAR(std::sqrt(NewFeatureCovariance(paper, f)(2, 2)), stereo, 1e-12);
  // A quarter of the step in z, 0.25 m at 2 m, is 0.25 / 4 in 1/z.
  FilterConfig edge;
  edge.depth.edge_sigma_fraction = 0.25;
  EXPECT_NEAR(std::sqrt(NewFeatureCovariance(edge, f)(2, 2)), stereo + 0.0625, 1e-12);
  // With the depth update's extra sigma (1 cm in z) as well.
  edge.depth.init_includes_extra_sigma = true;
  EXPECT_NEAR(std::sqrt(NewFeatureCovariance(edge, f)(2, 2)), stereo + 0.0625 + 0.0025, 1e-12);
}

TEST(EstimatorTest, DepthFeaturesGetTheirOwnPixelNoise) {
  Feature f;
  f.uv_px = {319.5, 239.5};
  FilterConfig config;
  config.features.depth_pixel_noise_px = 2.0;
  f.modality = FeatureModality::kVisual;
  const double visual = NewFeatureCovariance(config, f)(0, 0);
  f.modality = FeatureModality::kDepth;
  const double depth = NewFeatureCovariance(config, f)(0, 0);
  // On the axis d alpha / d u = 1 / fx: the bearing variance is (sigma / fx)^2.
  EXPECT_NEAR(visual, std::pow(1.0 / 615.0, 2), 1e-15);
  EXPECT_NEAR(depth, 4.0 * visual, 1e-15);
}

// An estimator started at rest with a small covariance that has taken one feature of
// `modality` at (100, 200) from a frame at t = 0.
std::unique_ptr<Estimator> TrackingOneFeature(
    const FilterConfig& config, FeatureModality modality = FeatureModality::kVisual) {
  auto estimator = std::make_unique<Estimator>(config);
  StateEstimate start;
  start.covariance = NavMatrix::Identity() * 1e-4;
  estimator->InitializeFromState(start);
  Feature f;
  f.uv_px = {100.0, 200.0};
  f.modality = modality;
  estimator->AddFeatures(0, {f}, CameraIntrinsics{});
  return estimator;
}

TEST(EstimatorTest, DropsAFeatureAfterRepeatedMisses) {
  const std::unique_ptr<Estimator> tracking = TrackingOneFeature(FilterConfig{});  // max_misses 3
  Estimator& estimator = *tracking;
  const CameraIntrinsics k;
  ASSERT_EQ(estimator.filter().state().ActiveCount(), 1);
  for (int miss = 1; miss <= 4; ++miss) {
    const EstimatorUpdateReport r = estimator.AddFeatures(miss * 100'000'000, {}, k);
    // Kept for max_misses frames without a match, dropped on the next one.
    EXPECT_EQ(r.frame.tracked_after, miss <= 3 ? 1 : 0) << miss;
    EXPECT_EQ(r.frame.lost, miss <= 3 ? 0 : 1) << miss;
  }
  // Its covariance rows are cleared with it.
  EXPECT_EQ(estimator.filter().state().covariance.bottomRows(75).cwiseAbs().maxCoeff(), 0.0);
}

// Whether the estimator still tracks the feature with this id.
bool Tracks(const Estimator& estimator, std::int64_t id) {
  for (const filter::FeatureSlot& slot : estimator.filter().state().slots) {
    if (slot.active && slot.id == id) return true;
  }
  return false;
}

TEST(EstimatorTest, RetiresDepthFeaturesAtTheirAgeLimit) {
  const CameraIntrinsics k;
  for (const FeatureModality modality : {FeatureModality::kVisual, FeatureModality::kDepth}) {
    FilterConfig config;
    config.features.max_depth_feature_age_frames = 5;
    const std::unique_ptr<Estimator> tracking = TrackingOneFeature(config, modality);
    Estimator& estimator = *tracking;
    ASSERT_EQ(estimator.filter().state().ActiveCount(), 1);
    Feature f;  // the same detection again in every frame
    f.uv_px = {100.0, 200.0};
    f.modality = modality;
    const std::int64_t id = estimator.filter().state().slots[0].id;
    // Matched in every frame: a visual feature stays; a depth feature is retired in the frame
    // it turns 5 frames old.
    for (int frame = 1; frame <= 8; ++frame) {
      const EstimatorUpdateReport r = estimator.AddFeatures(frame * 100'000'000, {f}, k);
      const bool expected = modality == FeatureModality::kVisual || frame < 5;
      EXPECT_EQ(Tracks(estimator, id), expected) << static_cast<int>(modality) << " " << frame;
      EXPECT_EQ(r.frame.lost, modality == FeatureModality::kDepth && frame == 5 ? 1 : 0) << frame;
    }
  }
}

// The feature of TrackingOneFeature seen `offset` px to the right in the next frame, with
// descriptor `second`; returns the tracked slot after that update. No IMU: the state is held
// between the frames.
filter::FeatureSlot TrackOnce(const FilterConfig& config, double offset, Descriptor256 second) {
  const std::unique_ptr<Estimator> estimator = TrackingOneFeature(config);
  Feature f;
  f.uv_px = {100.0 + offset, 200.0};
  f.descriptor = second;
  const EstimatorUpdateReport r = estimator->AddFeatures(100'000'000, {f}, CameraIntrinsics{});
  EXPECT_EQ(r.frame.used.Total(), 1);
  for (const filter::FeatureSlot& slot : estimator->filter().state().slots) {
    if (slot.active) return slot;
  }
  ADD_FAILURE() << "no tracked feature";
  return {};
}

double TrackedU(const filter::FeatureSlot& slot) {
  return filter::ProjectBearing(CameraIntrinsics{}, slot.x[0], slot.x[1]).uv_px.x();
}

TEST(EstimatorTest, HuberWeightingPullsLessOnLargeInnovations) {
  // Innovation sigma: sqrt(1 px^2 of the new bearing + 1 px^2 of the pixel) = 1.41 px.
  FilterConfig plain;
  plain.features.huber_sigma = 0.0;
  FilterConfig huber;
  huber.features.huber_sigma = 2.0;
  // (Equal variances to 1e-3 px^2 here, off the image centre; hence the 0.01 px tolerances.)
  // 1 px (0.7 sigma): no weighting, the same update; the bearing moves halfway.
  const double small = TrackedU(TrackOnce(plain, 1.0, {}));
  EXPECT_NEAR(small, 100.5, 0.01);
  EXPECT_NEAR(TrackedU(TrackOnce(huber, 1.0, {})), small, 1e-9);
  // 4 px (2.8 sigma, inside the gate): Huber inflates the pixel variance by 2.83 / 2, so the
  // bearing moves 4 / (1 + 1.41) px instead of 2.
  EXPECT_NEAR(TrackedU(TrackOnce(plain, 4.0, {})), 102.0, 0.01);
  const double r = std::sqrt(8.0) / 2.0;  // sqrt(chi2) / huber_sigma
  EXPECT_NEAR(TrackedU(TrackOnce(huber, 4.0, {})), 100.0 + 4.0 / (1.0 + r), 0.01);
}

TEST(EstimatorTest, KeepsTheFirstDescriptorUnlessAskedOtherwise) {
  Descriptor256 second;
  second.set(3).set(70).set(200);  // 3 bits from the first (all zero): still a match
  FilterConfig keep;
  EXPECT_EQ(TrackOnce(keep, 0.5, second).descriptor, Descriptor256{});
  FilterConfig follow;
  follow.features.keep_first_descriptor = false;
  EXPECT_EQ(TrackOnce(follow, 0.5, second).descriptor, second);
}

}  // namespace
}  // namespace dve
