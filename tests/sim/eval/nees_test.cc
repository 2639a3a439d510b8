#include "sim/eval/nees.h"

#include <gtest/gtest.h>

#include <cmath>

#include "estimator/core/so3.h"
#include "sim/random/random_stream.h"

namespace dve::eval {
namespace {

// Errors drawn from exactly the reported covariance must average NEES = 3 per block.
TEST(NeesTest, ErrorsDrawnFromTheCovarianceAverageThree) {
  RandomStream rng(3, "nees");
  Eigen::Matrix3d P_p;
  P_p << 0.04, 0.01, 0.0, 0.01, 0.09, 0.02, 0.0, 0.02, 0.01;
  const Eigen::Matrix3d P_theta = Eigen::Vector3d(1e-4, 4e-4, 9e-4).asDiagonal();
  const Eigen::Matrix3d L_p = P_p.llt().matrixL(), L_theta = P_theta.llt().matrixL();
  MatchedTrajectories matched;
  std::vector<PoseCovariance> covariances;
  constexpr int kPoses = 20000;
  for (int i = 0; i < kPoses; ++i) {
    StampedPose truth;
    truth.p_WB = Eigen::Vector3d(i * 0.01, 1.0, 2.0);
    truth.q_WB = so3::Exp(Eigen::Vector3d(0.1, 0.2, 0.001 * i));
    const Eigen::Vector3d n_p(rng.Normal(), rng.Normal(), rng.Normal());
    const Eigen::Vector3d n_theta(rng.Normal(), rng.Normal(), rng.Normal());
    StampedPose estimate = truth;
    estimate.p_WB += L_p * n_p;
    // q_true = q_est * Exp(dtheta)  =>  q_est = q_true * Exp(-dtheta)
    estimate.q_WB = so3::BoxPlus(truth.q_WB, -(L_theta * n_theta));
    matched.gt.push_back(truth);
    matched.est.push_back(estimate);
    covariances.push_back({P_p, P_theta});
  }
  const NeesSeries nees = ComputeNees(matched, covariances);
  // The mean of n chi-square(3) values has standard deviation sqrt(6 / n) = 0.017; 5 sigma.
  EXPECT_NEAR(nees.mean_position, 3.0, 0.09);
  EXPECT_NEAR(nees.mean_attitude, 3.0, 0.09);
}

TEST(NeesTest, RejectsMismatchedSizesAndIndefiniteCovariances) {
  MatchedTrajectories matched;
  matched.gt.resize(2);
  matched.est.resize(2);
  EXPECT_THROW(ComputeNees(matched, {PoseCovariance{}}), std::invalid_argument);
  PoseCovariance bad;
  bad.position_W(2, 2) = -1.0;
  EXPECT_THROW(ComputeNees(matched, {PoseCovariance{}, bad}), std::invalid_argument);
}

}  // namespace
}  // namespace dve::eval
