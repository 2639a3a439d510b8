#include "sim/control/mixer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dve {
namespace {

// The hexarotor of models/hexarotor.xml: firefly layout, arm 0.2895 m, alternating spins.
MultirotorGeometry Hexarotor() {
  MultirotorGeometry g;
  g.mass_kg = 2.6;
  g.inertia_B = Eigen::Vector3d(0.059, 0.078, 0.130).asDiagonal();
  for (int i = 0; i < 6; ++i) {
    const double angle = M_PI / 6.0 + i * M_PI / 3.0;
    RotorGeometry r;
    r.p_B = Eigen::Vector3d(0.2895 * std::cos(angle), 0.2895 * std::sin(angle), 0.037);
    r.reaction_torque_per_newton = (i % 2 == 0) ? 0.016754 : -0.016754;
    r.thrust_max_N = 13.9;
    g.rotors.push_back(r);
  }
  return g;
}

TEST(MixerTest, ReproducesAFeasibleWrenchExactly) {
  const Mixer mixer(Hexarotor());
  const Eigen::Vector3d torque(0.3, -0.2, 0.05);
  const MixerResult r = mixer.Mix(25.5, torque);
  EXPECT_FALSE(r.yaw_reduced || r.tilt_reduced || r.clamped);
  const Eigen::Vector4d w = mixer.Wrench(r.thrusts_N);
  // Pseudo-inverse of a full-rank 4 x 6 matrix: exact to round-off.
  EXPECT_NEAR(w[0], 25.5, 1e-12);
  EXPECT_LT((w.tail<3>() - torque).norm(), 1e-12);
}

TEST(MixerTest, GivesUpYawFirstWhenARotorWouldSaturate) {
  const Mixer mixer(Hexarotor());
  // Hover thrust with a huge yaw demand: roll and pitch zero must survive, yaw is cut.
  const MixerResult r = mixer.Mix(25.5, Eigen::Vector3d(0.0, 0.0, 5.0));
  EXPECT_TRUE(r.yaw_reduced);
  EXPECT_FALSE(r.tilt_reduced);
  const Eigen::Vector4d w = mixer.Wrench(r.thrusts_N);
  EXPECT_NEAR(w[0], 25.5, 1e-9);
  EXPECT_LT(w.segment<2>(1).norm(), 1e-9);
  EXPECT_GT(w[3], 0.0);
  EXPECT_LT(w[3], 5.0);
  EXPECT_TRUE((r.thrusts_N.array() >= -1e-12).all());
  EXPECT_TRUE((r.thrusts_N.array() <= 13.9 + 1e-12).all());
}

TEST(MixerTest, KeepsTiltOverCollectiveNearFullThrust) {
  const Mixer mixer(Hexarotor());
  // Near full collective with a roll demand: the collective is lowered to keep the roll torque.
  const MixerResult r = mixer.Mix(6 * 13.5, Eigen::Vector3d(2.0, 0.0, 0.0));
  EXPECT_TRUE(r.yaw_reduced);
  EXPECT_FALSE(r.tilt_reduced);
  const Eigen::Vector4d w = mixer.Wrench(r.thrusts_N);
  EXPECT_NEAR(w[1], 2.0, 1e-9);
  EXPECT_LT(w[0], 6 * 13.5);
  EXPECT_TRUE((r.thrusts_N.array() <= 13.9 + 1e-12).all());
}

TEST(MixerTest, CutsTiltWhenEvenTheFullRangeCannotDeliverIt) {
  const Mixer mixer(Hexarotor());
  const MixerResult r = mixer.Mix(25.5, Eigen::Vector3d(50.0, 0.0, 0.0));
  EXPECT_TRUE(r.tilt_reduced);
  EXPECT_TRUE((r.thrusts_N.array() >= -1e-12).all());
  EXPECT_TRUE((r.thrusts_N.array() <= 13.9 + 1e-12).all());
  EXPECT_GT(mixer.Wrench(r.thrusts_N)[1], 0.0);  // still rolls the right way
}

}  // namespace
}  // namespace dve
