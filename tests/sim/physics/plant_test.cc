#include "sim/physics/plant.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dve {
namespace {

constexpr TimeNs kOneMs = 1'000'000;

Plant FreeSpaceHexarotor() { return Plant::Load({"models/hexarotor.xml"}, kOneMs); }

TEST(PlantTest, HoverCommandHoldsPositionForOneSecond) {
  Plant plant = FreeSpaceHexarotor();
  const Eigen::Vector3d p0(0.5, -0.3, 1.5);
  plant.Reset(p0, Eigen::Quaterniond::Identity());
  const Eigen::VectorXd hover = Eigen::VectorXd::Constant(plant.RotorCount(), plant.HoverThrustN());
  double max_offset_m = 0.0;
  for (int k = 0; k < 1000; ++k) {
    plant.SetRotorCommands(hover);
    plant.Step();
    max_offset_m = std::max(max_offset_m, (plant.Truth().p_WB - p0).norm());
  }
  // The bound: 1 cm over 1 s (hover thrust balances gravity exactly and the rotor
  // layout is symmetric, so only round-off could move it).
  EXPECT_LT(max_offset_m, 0.01);
  EXPECT_EQ(plant.RotorCount(), 6);
  // m g / 6 with m = 2.6 kg and |g| = 9.81 m/s^2.
  EXPECT_NEAR(plant.HoverThrustN(), 2.6 * 9.81 / 6.0, 1e-9);
  // Thrust-to-weight about 3 (issue): 6 * 13.9 N / (2.6 kg * 9.81).
  EXPECT_NEAR(6 * plant.rotors().parameters().max_thrust_N / (2.6 * 9.81), 3.27, 0.01);
  // At hover the accelerometer reads +g along I's z (the IMU site is mounted level).
  EXPECT_NEAR((plant.Truth().f_I - Eigen::Vector3d(0, 0, 9.81)).norm(), 0.0, 1e-6);
}

TEST(PlantTest, TimeComesFromTheTickCount) {
  Plant plant = FreeSpaceHexarotor();
  plant.Reset({0, 0, 1}, Eigen::Quaterniond::Identity());
  for (int k = 0; k < 1234; ++k) plant.Step();
  EXPECT_EQ(plant.tick(), 1234);
  EXPECT_EQ(plant.time_ns(), 1234 * kOneMs);
  EXPECT_EQ(plant.Truth().t, 1234 * kOneMs);
  EXPECT_EQ(plant.mujoco().data()->time, ToSeconds(1234 * kOneMs));  // bit-exact, not summed
}

TEST(PlantTest, SpinDirectionsGiveTheReactionTorque) {
  Plant plant = FreeSpaceHexarotor();
  const double u = plant.HoverThrustN();
  // rotor_0, 2, 4 spin cw (gear +c_m): 10 % more thrust on them yaws the body positively.
  Eigen::VectorXd thrust = Eigen::VectorXd::Constant(6, u);
  thrust[0] = thrust[2] = thrust[4] = 1.1 * u;
  plant.Reset({0, 0, 1}, Eigen::Quaterniond::Identity(), thrust);
  const double c_m = 0.016754, izz = 0.130, mass = 2.6;
  // alpha_z = 3 c_m (0.1 u) / Izz; the cw rotors sit at 30, 150, 270 deg, so no roll or pitch.
  // Tolerance: only floating-point round-off of the rigid-body solve (1e-9 rad/s^2).
  EXPECT_NEAR(plant.Truth().alpha_WB_B.z(), 3 * c_m * 0.1 * u / izz, 1e-9);
  EXPECT_NEAR(plant.Truth().alpha_WB_B.head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(plant.Truth().a_WB_W.z(), 3 * 0.1 * u / mass, 1e-9);
}

TEST(PlantTest, RotorCommandsFollowTheMotorLag) {
  Plant plant = FreeSpaceHexarotor();
  plant.Reset({0, 0, 1}, Eigen::Quaterniond::Identity(), Eigen::VectorXd::Zero(6));
  plant.SetRotorCommands(Eigen::VectorXd::Constant(6, 10.0));
  for (int k = 0; k < 18; ++k) plant.Step();  // 18 ms ~ one time constant (18.2 ms)
  // 10 N (1 - exp(-18/18.2)): exact discretisation, so round-off only.
  EXPECT_NEAR(plant.rotors().thrust_N()[0], 10.0 * (1.0 - std::exp(-18.0 / 18.2)), 1e-9);
  plant.SetRotorCommands(Eigen::VectorXd::Constant(6, 100.0));
  EXPECT_EQ(plant.rotors().command_N()[0], 13.9);  // clamped at the thrust limit
}

// Finite differences of the IMU site's position and velocity agree with the reported velocity
// and acceleration, under a motion with rotation (asymmetric thrust), so the lever-arm terms
// and the frames of qvel/qacc are right.
TEST(PlantTest, ImuSiteTruthIsConsistentWithItsMotion) {
  Plant plant = FreeSpaceHexarotor();
  const double u = plant.HoverThrustN();
  Eigen::VectorXd thrust(6);
  thrust << 1.3 * u, 0.9 * u, 1.2 * u, 0.8 * u, 1.1 * u, 0.7 * u;
  plant.Reset({0, 0, 1}, Eigen::Quaterniond::Identity());
  plant.SetRotorCommands(thrust);
  for (int k = 0; k < 300; ++k) plant.Step();
  const double dt = 1e-3;
  const TruthState s0 = plant.Truth();
  plant.Step();
  const TruthState s1 = plant.Truth();
  plant.Step();
  const TruthState s2 = plant.Truth();
  ASSERT_GT(s1.w_WB_B.norm(), 0.3);  // the body does rotate
  // Central differences over 1 ms: error ~ dt^2/6 * jerk, jerk is O(10) m/s^3 here -> 2e-6 m/s;
  // semi-implicit Euler adds O(dt * a_dot) ~ 1e-2 m/s^2 in the acceleration check.
  EXPECT_LT(((s2.p_WI - s0.p_WI) / (2 * dt) - s1.v_WI_W).norm(), 1e-2 * s1.v_WI_W.norm() + 1e-4);
  EXPECT_LT(((s2.v_WI_W - s0.v_WI_W) / (2 * dt) - s1.a_WI_W).norm(), 2e-2 * s1.a_WI_W.norm() + 2e-2);
  // Specific force = R_IW (a_WI_W - g).
  const Eigen::Vector3d f = s1.q_WI.conjugate() * (s1.a_WI_W - Eigen::Vector3d(0, 0, -9.81));
  EXPECT_LT((f - s1.f_I).norm(), 1e-9);
  // The IMU site is rigid on B: w in I equals w in B rotated by q_BI (identity here).
  EXPECT_LT((s1.w_WI_I - s1.q_WI.conjugate() * (s1.q_WB * s1.w_WB_B)).norm(), 1e-12);
}

TEST(PlantTest, KinematicModeReportsThePrescribedMotion) {
  Plant plant = FreeSpaceHexarotor();
  plant.Reset({0, 0, 1}, Eigen::Quaterniond::Identity());
  // A walk along a circle of radius 1 m at 1 rad/s, turning with it (hand-held path).
  const double dt = 1e-3;
  TruthState previous;
  for (int k = 1; k <= 100; ++k) {
    const double t = k * dt;
    KinematicState s;
    s.p_WB = {std::cos(t), std::sin(t), 1.2};
    s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()));
    s.v_WB_W = {-std::sin(t), std::cos(t), 0.0};
    s.w_WB_B = {0.0, 0.0, 1.0};
    s.a_WB_W = {-std::cos(t), -std::sin(t), 0.0};
    previous = plant.Truth();
    plant.StepKinematic(s);
    EXPECT_EQ(plant.Truth().p_WB, s.p_WB);
  }
  const TruthState& now = plant.Truth();
  EXPECT_EQ(now.t, 100 * kOneMs);
  // The MuJoCo state follows (what the renderer draws): body position from mjData.
  const int body = plant.mujoco().RequireId(mjOBJ_BODY, "vehicle");
  EXPECT_NEAR((Eigen::Vector3d(plant.mujoco().data()->xpos + 3 * body) - now.p_WB).norm(), 0, 1e-12);
  // Backward difference of the IMU position over 1 ms: O(dt * a) = 1e-3 m/s.
  EXPECT_LT(((now.p_WI - previous.p_WI) / dt - now.v_WI_W).norm(), 2e-3);
}

TEST(PlantTest, CameraLooksForwardAndPitchesDown) {
  Plant plant = FreeSpaceHexarotor();
  plant.Reset({1, 2, 1}, Eigen::Quaterniond::Identity());
  const Eigen::Isometry3d X_WC = plant.CameraPose("d435");
  // Optical frame: z forward = body x, x right = body -y, y down = body -z.
  EXPECT_LT((X_WC.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-9);
  EXPECT_LT((X_WC.linear().col(0) + Eigen::Vector3d::UnitY()).norm(), 1e-9);
  EXPECT_LT((X_WC.linear().col(1) + Eigen::Vector3d::UnitZ()).norm(), 1e-9);
  const double pitch = 20.0 * M_PI / 180.0;
  plant.SetCameraPitch("d435", pitch);
  plant.SetCameraPitch("d435", pitch);  // absolute, not cumulative
  const Eigen::Vector3d z = plant.CameraPose("d435").linear().col(2);
  EXPECT_NEAR(z.z(), -std::sin(pitch), 1e-9);
  EXPECT_NEAR(z.x(), std::cos(pitch), 1e-9);
}

TEST(PlantTest, RejectsAModelWithoutAVehicle) {
  EXPECT_THROW(Plant(MujocoModel::FromXmlText("<mujoco/>", "empty"), kOneMs), MujocoError);
}

}  // namespace
}  // namespace dve
