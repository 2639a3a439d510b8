#include "sim/control/handheld_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "estimator/core/so3.h"

namespace dve {
namespace {

HandheldPathConfig TestPath() {
  HandheldPathConfig c;
  c.waypoints = {{Eigen::Vector3d(0, 0, 1.4), 0.0},
                 {Eigen::Vector3d(2, 0.5, 1.5), 30.0},
                 {Eigen::Vector3d(3, 2, 1.4), 100.0},
                 {Eigen::Vector3d(1, 3, 1.3), 170.0}};
  return c;
}

TEST(HandheldPathTest, AnalyticDerivativesMatchFiniteDifferences) {
  const HandheldPath path(TestPath());
  // Central differences with h = 1e-5 s: truncation ~h^2 times the third derivative (gait at
  // 2 pi 1.8 Hz: |p'''| < 1 m/s^3, |w''| < 10 rad/s^3) plus round-off 1e-16 / h^2 for the second
  // difference; the bounds below leave a factor >10 of margin.
  const double h = 1e-5;
  for (double t = 0.05; t < path.duration_s(); t += 0.37) {
    const KinematicSample a = path.At(t - h), b = path.At(t), c = path.At(t + h);
    EXPECT_LT(((c.p_WB - a.p_WB) / (2 * h) - b.v_WB_W).norm(), 1e-7) << t;
    EXPECT_LT(((c.v_WB_W - a.v_WB_W) / (2 * h) - b.a_WB_W).norm(), 1e-5) << t;
    // Body rate: R(t)^T R(t + h) = Exp(w h) to first order; centred as Log(R(t-h)^T R(t+h)) / 2h.
    const Eigen::Vector3d w = so3::Log(a.q_WB.conjugate() * c.q_WB) / (2 * h);
    EXPECT_LT((w - b.w_WB_B).norm(), 1e-6) << t;
    EXPECT_LT(((c.w_WB_B - a.w_WB_B) / (2 * h) - b.dw_WB_B).norm(), 1e-4) << t;
  }
}

TEST(HandheldPathTest, StartsAndEndsAtRestAndPassesTheEnds) {
  const HandheldPathConfig config = TestPath();
  const HandheldPath path(config);
  for (const double t : {-1.0, 0.0, path.duration_s(), path.duration_s() + 5.0}) {
    const KinematicSample s = path.At(t);
    EXPECT_LT(s.v_WB_W.norm(), 1e-12) << t;
    EXPECT_LT(s.a_WB_W.norm(), 1e-12) << t;
    EXPECT_LT(s.w_WB_B.norm(), 1e-12) << t;
  }
  EXPECT_LT((path.At(0.0).p_WB - config.waypoints.front().position).norm(), 1e-12);
  EXPECT_LT((path.At(path.duration_s()).p_WB - config.waypoints.back().position).norm(), 1e-12);
  EXPECT_NEAR(so3::ToRollPitchYaw(path.At(path.duration_s()).q_WB).z(), M_PI * 170.0 / 180.0,
              1e-12);
}

TEST(HandheldPathTest, MovesAtWalkingSpeedWithSmallWobbles) {
  const HandheldPathConfig config = TestPath();
  const HandheldPath path(config);
  double length = 0.0, max_tilt = 0.0, max_bob_rate = 0.0;
  Eigen::Vector3d last = path.At(0.0).p_WB;
  for (double t = 0.01; t <= path.duration_s(); t += 0.01) {
    const KinematicSample s = path.At(t);
    length += (s.p_WB - last).norm();
    last = s.p_WB;
    const Eigen::Vector3d rpy = so3::ToRollPitchYaw(s.q_WB);
    max_tilt = std::max({max_tilt, std::fabs(rpy.x()), std::fabs(rpy.y())});
    max_bob_rate = std::max(max_bob_rate, std::fabs(s.v_WB_W.z()));
  }
  // Mean speed: the spline's chord-length timing gives ~walking speed; the clamped ends and
  // the ramps slow it, the gait adds a little length.
  const double mean_speed = length / path.duration_s();
  EXPECT_GT(mean_speed, 0.6 * config.walking_speed_m_s);
  EXPECT_LT(mean_speed, 1.3 * config.walking_speed_m_s);
  // Tilt within the wobble amplitudes (2 deg each), and the bobbing moves z.
  EXPECT_LT(max_tilt, (2.0 + 0.1) * M_PI / 180.0);
  EXPECT_GT(max_bob_rate, 0.05);
}

}  // namespace
}  // namespace dve
