#include "estimator/core/so3.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/test_utilities/finite_difference.h"

namespace dve::so3 {
namespace {

using testing::NumericJacobian;
using testing::RelativeError;

// Rotation vectors covering the small-angle branch, ordinary angles and angles near pi.
std::vector<Eigen::Vector3d> SampleRotationVectors() {
  return {Eigen::Vector3d(0, 0, 0),        Eigen::Vector3d(1e-9, -2e-9, 3e-9),
          Eigen::Vector3d(3e-7, 1e-7, -2e-7), Eigen::Vector3d(0.1, -0.2, 0.3),
          Eigen::Vector3d(1.0, 0.5, -0.7), Eigen::Vector3d(0.0, 0.0, 3.0),
          Eigen::Vector3d(-1.5, 2.0, 0.4)};
}

// Round trips are limited by double rounding in sin/cos/atan2: 1e-12 rad is ~1e4 ulp of 1.
constexpr double kRoundTripTolerance = 1e-12;
// Central differences with h = 1e-6 on order-one functions: truncation ~1e-12, rounding
// ~1e-10 (eps / h); 1e-6 relative is the bound and leaves a wide margin.
constexpr double kJacobianTolerance = 1e-6;

TEST(So3Test, HatAndVeeAreInverseAndHatIsCrossProduct) {
  const Eigen::Vector3d a(0.3, -1.2, 2.0), b(-0.5, 0.7, 0.1);
  EXPECT_TRUE((Hat(a) * b).isApprox(a.cross(b), 1e-15));
  EXPECT_TRUE(Vee(Hat(a)).isApprox(a, 1e-15));
}

TEST(So3Test, ExpThenLogReturnsTheRotationVector) {
  for (const Eigen::Vector3d& phi : SampleRotationVectors()) {
    EXPECT_LT((Log(Exp(phi)) - phi).norm(), kRoundTripTolerance) << phi.transpose();
    EXPECT_NEAR(Exp(phi).norm(), 1.0, 1e-15);
  }
}

TEST(So3Test, LogThenExpReturnsTheRotationEvenForNegativeScalarPart) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(-0.3, 0.5, -0.1, 0.8).normalized();
  const Eigen::Quaterniond back = Exp(Log(q));
  EXPECT_NEAR(std::abs(back.dot(q)), 1.0, kRoundTripTolerance);
  EXPECT_LE(Log(q).norm(), M_PI + 1e-15);
}

TEST(So3Test, ExpMatchesEigenAngleAxis) {
  const Eigen::Vector3d phi(0.4, -0.9, 0.2);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(phi.norm(), phi.normalized()));
  EXPECT_NEAR(std::abs(Exp(phi).dot(expected)), 1.0, 1e-15);
}

TEST(So3Test, BoxMinusUndoesBoxPlus) {
  const Eigen::Quaterniond q = Exp(Eigen::Vector3d(0.2, 1.1, -0.4));
  for (const Eigen::Vector3d& delta : SampleRotationVectors()) {
    EXPECT_LT((BoxMinus(BoxPlus(q, delta), q) - delta).norm(), kRoundTripTolerance);
  }
}

TEST(So3Test, RightJacobianMatchesFiniteDifferences) {
  for (const Eigen::Vector3d& phi : SampleRotationVectors()) {
    // Jr maps a change of phi to the right perturbation of Exp(phi).
    const auto f = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
      return BoxMinus(Exp(phi + Eigen::Vector3d(d)), Exp(phi));
    };
    const Eigen::MatrixXd numeric = NumericJacobian(f, Eigen::VectorXd::Zero(3));
    EXPECT_LT(RelativeError(RightJacobian(phi), numeric), kJacobianTolerance) << phi.transpose();
  }
}

TEST(So3Test, LeftJacobianMatchesFiniteDifferences) {
  for (const Eigen::Vector3d& phi : SampleRotationVectors()) {
    const auto f = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
      return Log(Exp(phi + Eigen::Vector3d(d)) * Exp(phi).conjugate());
    };
    const Eigen::MatrixXd numeric = NumericJacobian(f, Eigen::VectorXd::Zero(3));
    EXPECT_LT(RelativeError(LeftJacobian(phi), numeric), kJacobianTolerance) << phi.transpose();
  }
}

TEST(So3Test, RightJacobianInverseIsTheInverse) {
  for (const Eigen::Vector3d& phi : SampleRotationVectors()) {
    EXPECT_TRUE((RightJacobian(phi) * RightJacobianInverse(phi))
                    .isApprox(Eigen::Matrix3d::Identity(), 1e-12))
        << phi.transpose();
  }
}

TEST(So3Test, BoxPlusJacobiansMatchFiniteDifferences) {
  const Eigen::Quaterniond q = Exp(Eigen::Vector3d(-0.3, 0.8, 1.2));
  for (const Eigen::Vector3d& delta : SampleRotationVectors()) {
    const Eigen::Quaterniond result = BoxPlus(q, delta);
    const auto by_delta = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
      return BoxMinus(BoxPlus(q, delta + Eigen::Vector3d(d)), result);
    };
    const auto by_q = [&](const Eigen::VectorXd& e) -> Eigen::VectorXd {
      return BoxMinus(BoxPlus(BoxPlus(q, Eigen::Vector3d(e)), delta), result);
    };
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
    EXPECT_LT(RelativeError(BoxPlusJacobianDelta(delta), NumericJacobian(by_delta, zero)),
              kJacobianTolerance);
    EXPECT_LT(RelativeError(BoxPlusJacobianQ(delta), NumericJacobian(by_q, zero)),
              kJacobianTolerance);
  }
}

TEST(So3Test, BoxMinusJacobiansMatchFiniteDifferences) {
  const Eigen::Quaterniond q0 = Exp(Eigen::Vector3d(0.5, -0.2, 0.9));
  for (const Eigen::Vector3d& delta : SampleRotationVectors()) {
    const Eigen::Quaterniond q1 = BoxPlus(q0, delta);
    const BoxMinusJacobians J = BoxMinusJacobian(q1, q0);
    const auto by_q1 = [&](const Eigen::VectorXd& e) -> Eigen::VectorXd {
      return BoxMinus(BoxPlus(q1, Eigen::Vector3d(e)), q0);
    };
    const auto by_q0 = [&](const Eigen::VectorXd& e) -> Eigen::VectorXd {
      return BoxMinus(q1, BoxPlus(q0, Eigen::Vector3d(e)));
    };
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
    EXPECT_LT(RelativeError(J.d_q1, NumericJacobian(by_q1, zero)), kJacobianTolerance);
    EXPECT_LT(RelativeError(J.d_q0, NumericJacobian(by_q0, zero)), kJacobianTolerance);
  }
}

TEST(So3Test, RollPitchYawRoundTripAndConvention) {
  const Eigen::Vector3d rpy(0.1, -0.4, 2.5);
  EXPECT_TRUE(ToRollPitchYaw(FromRollPitchYaw(rpy.x(), rpy.y(), rpy.z())).isApprox(rpy, 1e-14));
  // A pure yaw of +90 deg turns body x (forward) into world y.
  const Eigen::Vector3d forward_W = FromRollPitchYaw(0, 0, M_PI / 2) * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(forward_W.isApprox(Eigen::Vector3d::UnitY(), 1e-15));
}

}  // namespace
}  // namespace dve::so3
