// Every Jacobian of the filter against central finite differences (tests/test_utilities/
// finite_difference.h). Tolerance 1e-6 relative (the bound): the central difference
// with h = 1e-6 has truncation error ~h^2 |f'''| ~ 1e-12 and rounding error ~eps |f| / h ~ 1e-10
// for the O(1) quantities here, so a correct Jacobian passes with four orders of margin and a
// wrong term (of order 1e-3 or more for the chosen states) fails.
#include <gtest/gtest.h>

#include "estimator/core/so3.h"
#include "estimator/filter/bearing.h"
#include "estimator/filter/propagation.h"
#include "estimator/filter/update.h"
#include "tests/test_utilities/finite_difference.h"

namespace dve::filter {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using testing::NumericJacobian;
using testing::RelativeError;

constexpr double kTolerance = 1e-6;

CameraIntrinsics Intrinsics() { return CameraIntrinsics{}; }

TEST(BearingJacobianTest, PixelOfBearing) {
  for (const auto& ab : {Vector3d(0.1, -0.2, 0), Vector3d(-0.4, 0.3, 0), Vector3d(0, 0, 0)}) {
    const auto f = [&](const VectorXd& x) -> VectorXd {
      return ProjectBearing(Intrinsics(), x[0], x[1]).uv_px;
    };
    const VectorXd x = ab.head<2>();
    const PixelPrediction p = ProjectBearing(Intrinsics(), x[0], x[1]);
    ASSERT_TRUE(p.valid);
    // Pixels are O(600) per radian; compare in units of focal length so "relative" means it.
    EXPECT_LT(RelativeError(p.d_bearing / 615.0, NumericJacobian(f, x) / 615.0), kTolerance);
  }
}

TEST(BearingJacobianTest, BearingOfPixelInvertsProjection) {
  const Eigen::Vector2d uv(500.3, 81.7);
  const BearingFromPixel b = UnprojectPixel(Intrinsics(), uv);
  const PixelPrediction p = ProjectBearing(Intrinsics(), b.angles[0], b.angles[1]);
  // Round trip through atan/tan: a few ulps of a 600 px coordinate.
  EXPECT_LT((p.uv_px - uv).norm(), 1e-9);
  const auto f = [&](const VectorXd& x) -> VectorXd {
    return UnprojectPixel(Intrinsics(), x).angles;
  };
  EXPECT_LT(RelativeError(b.d_pixel * 615.0, NumericJacobian(f, uv) * 615.0), kTolerance);
  // The two Jacobians are inverses of each other.
  EXPECT_LT((b.d_pixel * p.d_bearing - Eigen::Matrix2d::Identity()).norm(), 1e-12);
}

TEST(BearingJacobianTest, FeatureDynamics) {
  const Vector3d feature(0.3, -0.25, 0.4);
  const Vector3d v_C(0.7, -0.3, 1.1), w_C(-0.5, 0.8, 0.35);
  const FeatureRate r = FeatureDynamics(feature, v_C, w_C);
  const auto by_feature = [&](const VectorXd& x) -> VectorXd {
    return FeatureDynamics(x, v_C, w_C).rate;
  };
  const auto by_v = [&](const VectorXd& x) -> VectorXd {
    return FeatureDynamics(feature, x, w_C).rate;
  };
  const auto by_w = [&](const VectorXd& x) -> VectorXd {
    return FeatureDynamics(feature, v_C, x).rate;
  };
  EXPECT_LT(RelativeError(r.d_feature, NumericJacobian(by_feature, feature)), kTolerance);
  EXPECT_LT(RelativeError(r.d_v_C, NumericJacobian(by_v, v_C)), kTolerance);
  EXPECT_LT(RelativeError(r.d_w_C, NumericJacobian(by_w, w_C)), kTolerance);
}

TEST(BearingJacobianTest, FeatureDynamicsMatchPointKinematics) {
  // The rate of (alpha, beta, rho) must agree with differentiating the point p_CF directly.
  const Vector3d feature(0.2, 0.1, 0.5);
  const Vector3d v_C(0.4, 0.2, -0.3), w_C(0.1, -0.6, 0.2);
  const Vector3d p = BearingVector(feature[0], feature[1]) / feature[2];
  const double h = 1e-6;
  const Vector3d p_next = p + h * (-w_C.cross(p) - v_C);
  const Vector3d p_prev = p - h * (-w_C.cross(p) - v_C);
  const auto param = [](const Vector3d& q) {
    const Eigen::Vector2d ab = BearingAngles(q);
    return Vector3d(ab[0], ab[1], 1.0 / q.norm());
  };
  const Vector3d numeric = (param(p_next) - param(p_prev)) / (2 * h);
  EXPECT_LT(RelativeError(FeatureDynamics(feature, v_C, w_C).rate, numeric), kTolerance);
}

// A state with a few active features, the perturbation map x [+] dx and its inverse.
struct PropagationCase {
  FilterState state{4};
  CameraMount mount;
  ImuInterval imu;

  PropagationCase(double dt) {
    state.nav.p_WI = {1.0, -2.0, 0.5};
    state.nav.q_WI = so3::FromRollPitchYaw(0.2, -0.3, 1.1);
    state.nav.v_I = {0.8, -0.4, 0.3};
    state.nav.b_g = {0.01, -0.02, 0.015};
    state.nav.b_a = {0.1, -0.05, 0.2};
    const Vector3d features[] = {{0.1, 0.2, 0.5}, {-0.4, 0.1, 0.25}, {0.3, -0.3, 1.0}};
    for (int i = 0; i < 3; ++i) {
      state.slots[i].active = true;
      state.slots[i].x = features[i];
    }
    mount.R_IC = so3::FromRollPitchYaw(-M_PI / 2, 0.05, -M_PI / 2).toRotationMatrix();
    mount.p_IC = {0.1, -0.03, 0.05};
    imu.w_m = {0.3, -0.5, 0.7};
    imu.f_m = {0.5, 1.0, 9.5};
    imu.dt = dt;
  }
  int dim() const { return FeatureIndex(state.max_features()); }
};

FilterState BoxPlus(FilterState s, const VectorXd& dx) {
  ApplyCorrection(dx, s);
  return s;
}

VectorXd BoxMinus(const FilterState& a, const FilterState& b) {
  VectorXd d = VectorXd::Zero(FeatureIndex(a.max_features()));
  d.segment<3>(kPos) = a.nav.p_WI - b.nav.p_WI;
  d.segment<3>(kAtt) = so3::BoxMinus(a.nav.q_WI, b.nav.q_WI);
  d.segment<3>(kVel) = a.nav.v_I - b.nav.v_I;
  d.segment<3>(kBg) = a.nav.b_g - b.nav.b_g;
  d.segment<3>(kBa) = a.nav.b_a - b.nav.b_a;
  for (int i = 0; i < a.max_features(); ++i) {
    if (a.slots[i].active) d.segment<3>(FeatureIndex(i)) = a.slots[i].x - b.slots[i].x;
  }
  return d;
}

MatrixXd AssemblePhi(const PropagationJacobians& J, const FilterState& s) {
  MatrixXd Phi = MatrixXd::Zero(FeatureIndex(s.max_features()), FeatureIndex(s.max_features()));
  Phi.topLeftCorner<kNavDim, kNavDim>() = J.nav;
  for (int i = 0; i < s.max_features(); ++i) {
    if (!s.slots[i].active) continue;
    const int r = FeatureIndex(i);
    Phi.block<3, 3>(r, r) = J.features[i].d_self;
    Phi.block<3, 3>(r, kVel) = J.features[i].d_v;
    Phi.block<3, 3>(r, kBg) = J.features[i].d_bg;
  }
  return Phi;
}

class PropagationJacobianTest : public ::testing::TestWithParam<double> {};

TEST_P(PropagationJacobianTest, StateTransition) {
  // dt = 0.005 is the filter's step; dt = 0.4 makes every dt-scaled term O(1), so an error in
  // any block shows above the tolerance.
  PropagationCase c(GetParam());
  PropagationJacobians J;
  FilterState nominal = c.state;
  PropagateMean(c.imu, c.mount, 9.81, nominal, &J);
  const auto step = [&](const VectorXd& dx) -> VectorXd {
    FilterState s = BoxPlus(c.state, dx);
    PropagateMean(c.imu, c.mount, 9.81, s, nullptr);
    return BoxMinus(s, nominal);
  };
  const MatrixXd numeric = NumericJacobian(step, VectorXd::Zero(c.dim()));
  EXPECT_LT(RelativeError(AssemblePhi(J, c.state), numeric), kTolerance);
}

TEST_P(PropagationJacobianTest, NoiseInputs) {
  PropagationCase c(GetParam());
  PropagationJacobians J;
  FilterState nominal = c.state;
  PropagateMean(c.imu, c.mount, 9.81, nominal, &J);
  const auto by_w = [&](const VectorXd& w) -> VectorXd {
    FilterState s = c.state;
    ImuInterval imu = c.imu;
    imu.w_m = w;
    PropagateMean(imu, c.mount, 9.81, s, nullptr);
    return BoxMinus(s, nominal);
  };
  const auto by_f = [&](const VectorXd& f) -> VectorXd {
    FilterState s = c.state;
    ImuInterval imu = c.imu;
    imu.f_m = f;
    PropagateMean(imu, c.mount, 9.81, s, nullptr);
    return BoxMinus(s, nominal);
  };
  MatrixXd G_w = MatrixXd::Zero(c.dim(), 3);
  G_w.topRows<kNavDim>() = J.nav_d_w;
  for (int i = 0; i < 3; ++i) G_w.middleRows<3>(FeatureIndex(i)) = -J.features[i].d_bg;
  MatrixXd G_f = MatrixXd::Zero(c.dim(), 3);
  G_f.topRows<kNavDim>() = J.nav_d_f;
  EXPECT_LT(RelativeError(G_w, NumericJacobian(by_w, c.imu.w_m)), kTolerance);
  EXPECT_LT(RelativeError(G_f, NumericJacobian(by_f, c.imu.f_m)), kTolerance);
}

INSTANTIATE_TEST_SUITE_P(Steps, PropagationJacobianTest, ::testing::Values(0.005, 0.4));

TEST(PropagationCovarianceTest, StructuredProductEqualsDenseProduct) {
  PropagationCase c(0.005);
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(c.dim(), c.dim());
  for (int r = 0; r < c.dim(); ++r) {
    for (int k = 0; k <= r; ++k) L(r, k) = 0.1 * std::sin(1.0 + r * 7 + k * 3) + (r == k);
  }
  for (int r = FeatureIndex(3); r < c.dim(); ++r) L.row(r).setZero();  // inactive slot
  c.state.covariance = L * L.transpose();
  const MatrixXd P0 = c.state.covariance;
  FilterConfig config;
  config.imu_noise.gyro_noise_density = 0.0;
  config.imu_noise.accel_noise_density = 0.0;
  config.imu_noise.gyro_bias_random_walk = 0.0;
  config.imu_noise.accel_bias_random_walk = 0.0;
  PropagationWorkspace w;
  Propagate(c.imu, c.mount, config, c.state, w);
  const MatrixXd Phi = AssemblePhi(w.jacobians, c.state);
  const MatrixXd expected = Phi * P0 * Phi.transpose();
  // Same products in another order: rounding ~1e-15 relative.
  EXPECT_LT(RelativeError(c.state.covariance, expected), 1e-12);
}

TEST(PropagationCovarianceTest, ProcessNoiseIsTheDiscretisedKalibrModel) {
  // P starts at zero, so after one step P = Q = G_w (sg^2 / dt) G_w^T + G_f (sa^2 / dt) G_f^T
  // + the random walks times dt, with the noise inputs checked by NoiseInputs above.
  PropagationCase c(0.005);
  FilterConfig config;
  config.features.bearing_random_walk = 1e-3;
  config.features.inverse_depth_random_walk = 2e-3;
  PropagationWorkspace w;
  Propagate(c.imu, c.mount, config, c.state, w);
  const auto& J = w.jacobians;
  const double dt = c.imu.dt;
  const auto& nz = config.imu_noise;
  MatrixXd G_w = MatrixXd::Zero(c.dim(), 3), G_f = MatrixXd::Zero(c.dim(), 3);
  G_w.topRows<kNavDim>() = J.nav_d_w;
  G_f.topRows<kNavDim>() = J.nav_d_f;
  for (int i = 0; i < 3; ++i) G_w.middleRows<3>(FeatureIndex(i)) = -J.features[i].d_bg;
  MatrixXd Q = G_w * G_w.transpose() * (nz.gyro_noise_density * nz.gyro_noise_density / dt) +
               G_f * G_f.transpose() * (nz.accel_noise_density * nz.accel_noise_density / dt);
  for (int k = 0; k < 3; ++k) {
    Q(kBg + k, kBg + k) += nz.gyro_bias_random_walk * nz.gyro_bias_random_walk * dt;
    Q(kBa + k, kBa + k) += nz.accel_bias_random_walk * nz.accel_bias_random_walk * dt;
  }
  for (int i = 0; i < 3; ++i) {
    const int r = FeatureIndex(i);
    Q(r, r) += 1e-6 * dt;
    Q(r + 1, r + 1) += 1e-6 * dt;
    Q(r + 2, r + 2) += 4e-6 * dt;
  }
  // Entries are ~1e-10; compare relative to the largest one, rounding ~1e-15 of it.
  const double scale = Q.cwiseAbs().maxCoeff();
  EXPECT_LT((c.state.covariance - Q).cwiseAbs().maxCoeff() / scale, 1e-12);
  EXPECT_EQ(c.state.covariance.bottomRightCorner(3, 3).cwiseAbs().maxCoeff(), 0.0);  // inactive
}

TEST(UpdateJacobianTest, PixelOfStateTouchesOnlyTheBearing) {
  PropagationCase c(0.005);
  c.state.covariance.setIdentity();
  const int slot = 1;
  const FeaturePrediction pred = PredictFeature(c.state, slot, Intrinsics(), 1.0);
  ASSERT_TRUE(pred.valid);
  const auto pixel = [&](const VectorXd& dx) -> VectorXd {
    return PredictFeature(BoxPlus(c.state, dx), slot, Intrinsics(), 1.0).uv_px;
  };
  MatrixXd H = MatrixXd::Zero(2, c.dim());
  H.middleCols<2>(FeatureIndex(slot)) = pred.d_bearing;
  EXPECT_LT(RelativeError(H / 615.0, NumericJacobian(pixel, VectorXd::Zero(c.dim())) / 615.0),
            kTolerance);
  // S = H P H^T + R.
  EXPECT_LT((pred.S - (H * H.transpose() + Eigen::Matrix2d::Identity())).norm(), 1e-9);
}

// A feature 2.5 m away, low in the image, seen by a camera that moves sideways and turns: the
// rolling shutter's row offset is then about +7 ms.
struct ShutterCase {
  FilterState state{3};
  CameraMotion motion;
  Vector3d p_CF;  // the landmark in C at the frame's time [m]
  ShutterCase() {
    p_CF = Vector3d(0.4, 0.9, 2.3).normalized() * 2.5;
    FeatureSlot& slot = state.slots[1];
    slot.active = true;
    slot.x << BearingAngles(p_CF), 1.0 / p_CF.norm();
    state.covariance.setIdentity();
    state.covariance *= 1e-4;
    motion.v_C = Vector3d(0.5, 0.0, 0.1);
    motion.w_C = Vector3d(0.05, 0.2, -0.1);
    motion.row_readout_s = 5e-5;
    motion.exposure_s = 0.03;
  }
  // The landmark's pixel at time dt after the frame's, by exact rigid-body kinematics.
  Eigen::Vector2d PixelAt(double dt) const {
    const Eigen::Matrix3d R_C0C1 = so3::Exp(dt * motion.w_C).toRotationMatrix();
    const Eigen::Vector2d angles = BearingAngles(R_C0C1.transpose() * (p_CF - dt * motion.v_C));
    return ProjectBearing(Intrinsics(), angles[0], angles[1]).uv_px;
  }
};

TEST(UpdateTest, ARollingShutterPredictsAFeatureAtItsRowsTime) {
  ShutterCase c;
  CameraMotion global = c.motion;
  global.row_readout_s = 0.0;
  const FeaturePrediction at_frame = PredictFeature(c.state, 1, Intrinsics(), 1.0, global);
  const FeaturePrediction at_row = PredictFeature(c.state, 1, Intrinsics(), 1.0, c.motion);
  ASSERT_TRUE(at_frame.valid && at_row.valid);
  const double row_dt = (at_frame.uv_px.y() - 239.5) * c.motion.row_readout_s;
  ASSERT_GT(row_dt, 0.005);
  // The row's time moves the pixel by about a pixel; the first-order step leaves under 0.02 px
  // of it against exact kinematics (the row itself is found from the frame-time pixel).
  const Eigen::Vector2d exact = c.PixelAt(row_dt);
  EXPECT_GT((exact - at_frame.uv_px).norm(), 0.5);
  EXPECT_LT((at_row.uv_px - exact).norm(), 0.02);
  // A depth feature comes from the global-shutter depth imagers: no shift, no smear.
  const CameraMotion depth = c.motion.SeenBy(FeatureModality::kDepth);
  EXPECT_EQ(PredictFeature(c.state, 1, Intrinsics(), 1.0, depth).uv_px, at_frame.uv_px);
  // A feature seen at its row is put back at the frame's time when it starts.
  const Vector3d seen(BearingAngles(Vector3d(0, 0, 1)).x(), 0.0, 0.4);
  const Eigen::Vector2d uv = ProjectBearing(Intrinsics(), seen[0], seen[1]).uv_px;
  EXPECT_EQ(FeatureAtFrameTime(seen, uv, Intrinsics(), depth), seen);
}

TEST(UpdateJacobianTest, ARollingShutterPixelOfBearingIncludesItsRowsTime) {
  ShutterCase c;
  const FeaturePrediction pred = PredictFeature(c.state, 1, Intrinsics(), 1.0, c.motion);
  const auto pixel = [&](const VectorXd& ab) -> VectorXd {
    FilterState s = c.state;
    s.slots[1].x.head<2>() += ab;
    return PredictFeature(s, 1, Intrinsics(), 1.0, c.motion).uv_px;
  };
  EXPECT_LT(RelativeError(pred.d_bearing / 615.0,
                          NumericJacobian(pixel, VectorXd::Zero(2)) / 615.0),
            kTolerance);
}

TEST(UpdateTest, AnExposureGrowsThePixelNoiseAlongTheSmear) {
  ShutterCase c;
  CameraMotion still_shutter = c.motion;
  still_shutter.exposure_s = 0.0;
  const FeaturePrediction sharp = PredictFeature(c.state, 1, Intrinsics(), 1.0, still_shutter);
  const FeaturePrediction smeared = PredictFeature(c.state, 1, Intrinsics(), 1.0, c.motion);
  // The image velocity by central differences of exact kinematics (the rolling shutter moves
  // where it is taken by a few ms: a small change of the velocity, within 1 %).
  const double h = 1e-4;
  const Eigen::Vector2d velocity_px_s = (c.PixelAt(h) - c.PixelAt(-h)) / (2 * h);
  const Eigen::Vector2d smear_px = c.motion.exposure_s * velocity_px_s;
  ASSERT_GT(smear_px.norm(), 3.0);  // a few pixels, as the flights have
  const Eigen::Matrix2d added = smeared.S - sharp.S;
  const Eigen::Matrix2d expected = smear_px * smear_px.transpose() / 12.0;
  EXPECT_LT((added - expected).norm(), 0.02 * expected.norm());
  // Across the smear nothing is added.
  const Eigen::Vector2d across(-smear_px.y(), smear_px.x());
  EXPECT_LT(across.dot(added * across) / across.squaredNorm(), 0.02 * expected.norm());
}

// A dense, positive definite covariance over the nav state and the first three feature slots
// (L L^T with L lower triangular, entries 0.05 cos(phase + row_step r + col_step k) plus 0.1 on
// the diagonal), zero elsewhere.
MatrixXd SomeCovariance(int dim, double phase, int row_step, int col_step) {
  MatrixXd L = MatrixXd::Zero(dim, dim);
  for (int r = 0; r < FeatureIndex(3); ++r) {
    for (int k = 0; k <= r; ++k) {
      L(r, k) = 0.05 * std::cos(phase + r * row_step + k * col_step) + 0.1 * (r == k);
    }
  }
  return L * L.transpose();
}

TEST(UpdateTest, JosephUpdateMatchesTextbookForm) {
  PropagationCase c(0.005);
  c.state.covariance = SomeCovariance(c.dim(), 2.0, 5, 11);
  const MatrixXd P0 = c.state.covariance;
  const int slot = 2;
  const double pixel_var = 2.0;
  const FeaturePrediction pred = PredictFeature(c.state, slot, Intrinsics(), pixel_var);
  const Eigen::Vector2d z = pred.uv_px + Eigen::Vector2d(1.5, -0.7);
  UpdateWorkspace w;
  ApplyPixelUpdate(slot, pred, z, c.state, w);
  MatrixXd H = MatrixXd::Zero(2, c.dim());
  H.middleCols<2>(FeatureIndex(slot)) = pred.d_bearing;
  const MatrixXd S = H * P0 * H.transpose() + pixel_var * Eigen::Matrix2d::Identity();
  const MatrixXd K = P0 * H.transpose() * S.inverse();
  const MatrixXd IKH = MatrixXd::Identity(c.dim(), c.dim()) - K * H;
  const MatrixXd joseph =
      IKH * P0 * IKH.transpose() + pixel_var * K * K.transpose();
  // Algebraically identical; rounding of O(1e-2) entries times pixel Jacobians ~600.
  EXPECT_LT(RelativeError(c.state.covariance, joseph), 1e-10);
  EXPECT_LT(RelativeError(w.dx, K * (z - pred.uv_px)), 1e-10);
}

TEST(UpdateJacobianTest, DepthOfStateTouchesOnlyTheFeature) {
  PropagationCase c(0.005);
  const int slot = 1;
  const DepthPrediction pred = PredictDepth(c.state.slots[slot]);
  const auto depth = [&](const VectorXd& dx) -> VectorXd {
    return VectorXd::Constant(1, PredictDepth(BoxPlus(c.state, dx).slots[slot]).z_m);
  };
  MatrixXd H = MatrixXd::Zero(1, c.dim());
  H.middleCols<3>(FeatureIndex(slot)) = pred.d_feature;
  EXPECT_LT(RelativeError(H, NumericJacobian(depth, VectorXd::Zero(c.dim()))), kTolerance);
  const Eigen::Vector3d& x = c.state.slots[slot].x;
  EXPECT_NEAR(pred.z_m, std::cos(x[0]) * std::cos(x[1]) / x[2], 1e-12);
}

TEST(UpdateTest, ScalarSlotUpdateMatchesTextbookFormAndGates) {
  PropagationCase c(0.005);
  c.state.covariance = SomeCovariance(c.dim(), 1.0, 3, 7);
  const MatrixXd P0 = c.state.covariance;
  const int slot = 2;
  const DepthPrediction pred = PredictDepth(c.state.slots[slot]);
  const double r = 0.02 * 0.02, y = 0.03;
  MatrixXd H = MatrixXd::Zero(1, c.dim());
  H.middleCols<3>(FeatureIndex(slot)) = pred.d_feature;
  const double S = (H * P0 * H.transpose())(0, 0) + r;

  // A gate below the innovation's chi-square leaves the state alone.
  FilterState untouched = c.state;
  UpdateWorkspace w;
  EXPECT_NEAR(ApplySlotScalarUpdate(slot, pred.d_feature, y, r, 0.5 * y * y / S, untouched, w),
              y * y / S, 1e-12);
  EXPECT_EQ(untouched.covariance, P0);

  EXPECT_NEAR(ApplySlotScalarUpdate(slot, pred.d_feature, y, r, 1e9, c.state, w), y * y / S,
              1e-12);
  const MatrixXd K = P0 * H.transpose() / S;
  const MatrixXd IKH = MatrixXd::Identity(c.dim(), c.dim()) - K * H;
  const MatrixXd joseph = IKH * P0 * IKH.transpose() + r * K * K.transpose();
  EXPECT_LT(RelativeError(c.state.covariance, joseph), 1e-10);
  EXPECT_LT(RelativeError(w.dx, K * y), 1e-10);
}

}  // namespace
}  // namespace dve::filter
