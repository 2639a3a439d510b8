#include "sim/physics/rotor_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dve {
namespace {

RotorParameters Asymmetric() {
  RotorParameters p;
  p.max_thrust_N = 10.0;
  p.time_constant_up_s = 0.0125;
  p.time_constant_down_s = 0.025;
  return p;
}

// The lag is integrated exactly, so only double round-off separates it from the closed form.
constexpr double kExactTolerance = 1e-12;

TEST(RotorModelTest, RisesWithTheUpTimeConstant) {
  RotorModel rotors(2, Asymmetric());
  rotors.SetCommands(Eigen::Vector2d(4.0, 8.0));
  for (int k = 0; k < 125; ++k) rotors.Advance(1e-4);  // 12.5 ms = one tau_up
  EXPECT_NEAR(rotors.thrust_N()[0], 4.0 * (1.0 - std::exp(-1.0)), kExactTolerance);
  EXPECT_NEAR(rotors.thrust_N()[1], 8.0 * (1.0 - std::exp(-1.0)), kExactTolerance);
}

TEST(RotorModelTest, FallsWithTheDownTimeConstant) {
  RotorModel rotors(1, Asymmetric());
  rotors.Reset(Eigen::VectorXd::Constant(1, 6.0));
  rotors.SetCommands(Eigen::VectorXd::Constant(1, 2.0));
  rotors.Advance(0.025);  // one tau_down, in a single tick: exact for a held command
  EXPECT_NEAR(rotors.thrust_N()[0], 2.0 + 4.0 * std::exp(-1.0), kExactTolerance);
}

TEST(RotorModelTest, ClampsCommandsToTheThrustRange) {
  RotorModel rotors(2, Asymmetric());
  rotors.Reset(Eigen::Vector2d(-3.0, 25.0));
  EXPECT_EQ(rotors.thrust_N()[0], 0.0);
  EXPECT_EQ(rotors.thrust_N()[1], 10.0);
}

TEST(RotorModelTest, RejectsWrongSizeAndNonFiniteCommands) {
  RotorModel rotors(2, Asymmetric());
  EXPECT_THROW(rotors.SetCommands(Eigen::Vector3d(1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(rotors.SetCommands(Eigen::Vector2d(1, NAN)), std::invalid_argument);
}

}  // namespace
}  // namespace dve
