// The flicker model of an IMU bias (estimator/core/imu_flicker.h).
#include "estimator/core/imu_flicker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace dve {
namespace {

// The VN-100 gyro (sim/scenario/imu_config.h): N [rad/s/sqrt(Hz)], K [rad/s^2/sqrt(Hz)],
// in-run stability [rad/s].
constexpr double kNoise = 6.11e-5, kWalk = 4.0e-6, kStability = 4.8481368e-5;

TEST(ImuFlickerTest, TheSolvedVarianceFloorsTheAllanDeviationAtTheStability) {
  const double component = FlickerComponentVariance(kStability, kNoise, kWalk);
  double minimum = INFINITY;
  for (double tau = 0.01; tau < 1e4; tau *= 1.01) {
    minimum = std::min(minimum, ImuAllanVariance(kNoise, kWalk, component, tau));
  }
  EXPECT_NEAR(std::sqrt(minimum), kStability, 1e-3 * kStability);
  EXPECT_EQ(FlickerComponentVariance(0.0, kNoise, kWalk), 0.0);
  EXPECT_THROW(FlickerComponentVariance(0.9 * AllanFloorWithoutFlicker(kNoise, kWalk), kNoise,
                                        kWalk),
               std::invalid_argument);
}

}  // namespace
}  // namespace dve
