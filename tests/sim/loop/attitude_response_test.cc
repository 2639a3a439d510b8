// The attitude loop on the real plant behaves like the first-order model the MPC assumes
// (MpcConfig: roll/pitch time constant 0.1 s, gain 1).
#include <gtest/gtest.h>

#include <cmath>

#include "estimator/core/so3.h"
#include "sim/control/attitude_controller.h"
#include "sim/loop/vehicle_geometry.h"
#include "sim/physics/plant.h"
#include "sim/scenario/control_config.h"

namespace dve {
namespace {

TEST(AttitudeResponseTest, RollStepIsCloseToTheMpcModel) {
  Plant plant = Plant::Load({"models/hexarotor.xml"}, PeriodNs(1000.0));
  plant.Reset(Eigen::Vector3d(0, 0, 10), Eigen::Quaterniond::Identity());
  AttitudeController controller(AttitudeControlConfig{}, VehicleGeometry(plant));
  AttitudeCommand command;
  command.roll = 0.1;  // rad
  command.thrust_N = plant.MassKg() * 9.81;
  double t50 = -1.0, peak = 0.0;
  for (int tick = 1; tick <= 1500; ++tick) {
    const TruthState& truth = plant.Truth();
    plant.SetRotorCommands(controller.Update(command, truth.q_WB, truth.w_WB_B, 1e-3).thrusts_N);
    plant.Step();
    const double roll = so3::ToRollPitchYaw(plant.Truth().q_WB).x();
    peak = std::max(peak, roll);
    if (t50 < 0.0 && roll >= 0.05) t50 = tick * 1e-3;
  }
  const Eigen::Vector3d rpy = so3::ToRollPitchYaw(plant.Truth().q_WB);
  // Gain 1: the rate integral removes the steady error (0.5 % of the step allows for the
  // remaining slow integral transient).
  EXPECT_NEAR(rpy.x(), 0.1, 5e-4);
  EXPECT_NEAR(rpy.y(), 0.0, 5e-4);
  // First order with tau = 0.1 s reaches half the step at 0.069 s; the loop's double pole at
  // 20 rad/s plus the 18 ms rotor lag reach it later. Accept 0.05-0.15 s.
  EXPECT_GT(t50, 0.05);
  EXPECT_LT(t50, 0.15);
  EXPECT_LT(peak, 0.1 * 1.1);  // at most 10 % overshoot
  std::printf("roll step 0.1 rad: half-way at %.3f s, peak %.4f rad\n", t50, peak);
}

}  // namespace
}  // namespace dve
