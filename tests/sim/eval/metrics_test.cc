#include "sim/eval/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "estimator/core/so3.h"

namespace dve::eval {
namespace {

// A 3D loop with changing attitude, sampled at 20 Hz for 30 s (about 28 m of path).
Trajectory MakeLoop() {
  Trajectory t;
  for (int i = 0; i <= 600; ++i) {
    const double s = i * 0.05;
    StampedPose p;
    p.t = SecondsToNs(s);
    p.p_WB = Eigen::Vector3d(3.0 * std::cos(0.3 * s), 2.0 * std::sin(0.3 * s), 1.0 + 0.3 * std::sin(s));
    p.q_WB = so3::FromRollPitchYaw(0.1 * std::sin(s), 0.05 * std::cos(0.7 * s), 0.3 * s + 1.57);
    t.push_back(p);
  }
  return t;
}

MatchedTrajectories Transformed(const Trajectory& gt, double scale, const Eigen::Matrix3d& R,
                                const Eigen::Vector3d& t) {
  // est = T^-1 gt, so that aligning est onto gt must find (scale, R, t).
  MatchedTrajectories m{gt, gt};
  for (StampedPose& p : m.est) {
    p.p_WB = R.transpose() * (p.p_WB - t) / scale;
    p.q_WB = Eigen::Quaterniond(R.transpose()) * p.q_WB;
  }
  return m;
}

// Exact data: alignments and errors are limited by double round-off, ~1e-12 at these scales.
constexpr double kExact = 1e-9;

TEST(MetricsTest, SummarizeUsesPopulationStdAndNumpyMedian) {
  const ErrorStatistics s = Summarize({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_EQ(Summarize({}).count, 0u);
}

TEST(MetricsTest, Sim3AlignmentRecoversTheTransform) {
  const Eigen::Matrix3d R = so3::Exp(Eigen::Vector3d(0.3, -0.5, 1.2)).toRotationMatrix();
  const MatchedTrajectories m = Transformed(MakeLoop(), 1.7, R, Eigen::Vector3d(4, -2, 0.5));
  const AbsoluteError sim3 = ComputeAbsoluteError(m, Alignment::kSim3);
  EXPECT_NEAR(sim3.transform.scale, 1.7, kExact);
  EXPECT_TRUE(sim3.transform.R.isApprox(R, kExact));
  EXPECT_LT(sim3.translation_m.max, kExact);
  EXPECT_LT(sim3.rotation_deg.max, 1e-5);  // acos near 1 loses half the digits
  // SE3 cannot undo the scale, so some error is left.
  EXPECT_GT(ComputeAbsoluteError(m, Alignment::kSe3).translation_m.rmse, 0.1);
}

TEST(MetricsTest, PosYawUndoesYawAndTranslationOnly) {
  const Trajectory gt = MakeLoop();
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const AbsoluteError aligned =
      ComputeAbsoluteError(Transformed(gt, 1.0, yaw, Eigen::Vector3d(1, 2, 3)), Alignment::kPosYaw);
  EXPECT_LT(aligned.translation_m.max, kExact);
  EXPECT_TRUE(aligned.transform.R.isApprox(yaw, kExact));
  // A roll offset is not removed by a 4-DoF alignment.
  const Eigen::Matrix3d roll = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_GT(ComputeAbsoluteError(Transformed(gt, 1.0, roll, {0, 0, 0}), Alignment::kPosYaw)
                .translation_m.rmse,
            0.01);
}

TEST(MetricsTest, AlignmentRejectsDegeneratePositions) {
  MatchedTrajectories line;
  for (int i = 0; i < 10; ++i) {
    StampedPose p;
    p.p_WB = Eigen::Vector3d(i, 0, 0);
    line.gt.push_back(p);
    line.est.push_back(p);
  }
  EXPECT_THROW(ComputeAbsoluteError(line, Alignment::kSe3), std::invalid_argument);
  line.gt.resize(2);
  line.est.resize(2);
  EXPECT_THROW(ComputeAbsoluteError(line, Alignment::kPosYaw), std::invalid_argument);
  EXPECT_NO_THROW(ComputeAbsoluteError(line, Alignment::kNone));
}

TEST(MetricsTest, RelativeErrorIgnoresAGlobalTransformAndSeesAScaleError) {
  const Trajectory gt = MakeLoop();
  const Eigen::Matrix3d R = so3::Exp(Eigen::Vector3d(0.1, 0.2, -2.0)).toRotationMatrix();
  const std::vector<double> lengths = DefaultRelativeLengths(PathLength(gt));
  ASSERT_EQ(lengths.size(), 5u);
  EXPECT_DOUBLE_EQ(lengths[0], std::floor(0.1 * PathLength(gt) * 100.0) / 100.0);
  for (const RelativeError& e : ComputeRelativeErrors(Transformed(gt, 1.0, R, {5, 5, 5}), lengths)) {
    EXPECT_GT(e.translation_m.count, 100u);
    EXPECT_LT(e.translation_m.max, kExact);
    EXPECT_LT(e.rotation_deg.max, 1e-5);
  }
  // An estimate 2 % too small: every segment's translation error is 2 % of its displacement,
  // which is at most (and on this loop close to) 2 % of its length.
  for (const RelativeError& e : ComputeRelativeErrors(Transformed(gt, 1.02, R, {0, 0, 0}), lengths)) {
    EXPECT_LT(e.translation_percent.max, 2.0 / 1.02 + 1e-6);
    EXPECT_GT(e.translation_percent.mean, 0.5);
    EXPECT_LT(e.rotation_deg.max, 1e-5);
  }
}

TEST(MetricsTest, FinalDriftIsTheLastErrorOverDistance) {
  MatchedTrajectories m{MakeLoop(), MakeLoop()};
  m.est.back().p_WB += Eigen::Vector3d(0.3, 0.4, 0.0);
  const FinalDrift drift = ComputeFinalDrift(m, SimilarityTransform{});
  EXPECT_NEAR(drift.final_error_m, 0.5, 1e-12);
  EXPECT_NEAR(drift.final_error_percent, 50.0 / PathLength(m.gt), 1e-12);
}

}  // namespace
}  // namespace dve::eval
