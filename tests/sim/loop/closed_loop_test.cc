#include "sim/loop/closed_loop.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dve {
namespace {

Scenario HoverScenario(double duration_s) {
  Scenario s;
  s.name = "hover_test";
  s.duration_s = duration_s;
  s.world.start_p_WB = Eigen::Vector3d(0.0, 0.0, 1.0);
  s.reference.kind = "hover";
  s.reference.hover_position = Eigen::Vector3d(0.0, 0.0, 1.0);
  return s;
}

TEST(ClosedLoopTest, HoversWithinOneCentimetre) {
  auto loop = ClosedLoop::TruthFedFlight(HoverScenario(10.0), nullptr);
  double worst = 0.0;
  while (loop->now_ns() < SecondsToNs(10.0)) {
    loop->Step();
    worst = std::max(worst, (loop->plant().Truth().p_WB - Eigen::Vector3d(0, 0, 1)).norm());
  }
  std::printf("worst %.6f\n", worst);
  EXPECT_LT(worst, 0.01);
}

}  // namespace
}  // namespace dve
