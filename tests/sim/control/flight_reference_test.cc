#include "sim/control/flight_reference.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dve {
namespace {

// Central differences of the reference's position and velocity, compared with its analytic
// velocity and acceleration. h = 1e-5 s: truncation h^2 |p'''| / 6 ~ 1e-10 plus round-off
// 1e-16 / h ~ 1e-11, so 1e-6 m/s and 1e-4 m/s^2 (velocity differenced again) are safe; away
// from segment joins only (where the derivative of the acceleration jumps).
void ExpectConsistentDerivatives(const FlightReference& reference, double t) {
  const double h = 1e-5;
  const FlightReferencePoint a = reference.At(t - h), b = reference.At(t), c = reference.At(t + h);
  EXPECT_LT(((c.p_W - a.p_W) / (2 * h) - b.v_W).norm(), 1e-6) << "t = " << t;
  EXPECT_LT(((c.v_W - a.v_W) / (2 * h) - b.a_W).norm(), 1e-4) << "t = " << t;
}

ReferenceConfig Rectangle(const std::string& corner) {
  ReferenceConfig r;
  r.kind = "rectangle";
  r.rectangle.corner = corner;
  r.rectangle.start = Eigen::Vector3d(-2.4, -0.975, 1.0);
  return r;
}

TEST(FlightReferenceTest, MinimumJerkMoveStartsAndEndsAtRest) {
  FlightReference reference;
  reference.Append(MakeMinimumJerkMove(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, 4, 0), 1.0,
                                       0.0));
  EXPECT_DOUBLE_EQ(reference.end_time_s(), 1.875 * 5.0);  // peak speed 1.875 x mean
  const FlightReferencePoint mid = reference.At(0.5 * reference.end_time_s());
  EXPECT_NEAR(mid.v_W.norm(), 1.0, 1e-12);  // the peak is in the middle
  for (const double t : {0.0, reference.end_time_s(), 100.0}) {
    EXPECT_LT(reference.At(t).v_W.norm(), 1e-12);
    EXPECT_LT(reference.At(t).a_W.norm(), 1e-12);
  }
  EXPECT_LT((reference.At(100.0).p_W - Eigen::Vector3d(3, 4, 0)).norm(), 1e-12);
}

TEST(FlightReferenceTest, StopRectangleVisitsEveryCornerAtRest) {
  const ReferenceConfig config = Rectangle("stop");
  const Eigen::Vector3d start(-2.4, -0.975, 0.2);
  const FlightReference reference = MakeFlightReference(config, start);
  // Take-off: climb (0.8 m) and settle, then each side takes 1.875 * side / speed.
  const double climb = 1.875 * 0.8 / config.takeoff_speed_m_s;
  double t = climb + config.settle_s;
  const double sides[4] = {4.8, 1.95, 4.8, 1.95};
  const Eigen::Vector3d corners[4] = {{-2.4, -0.975, 1.0}, {2.4, -0.975, 1.0},
                                      {2.4, 0.975, 1.0}, {-2.4, 0.975, 1.0}};
  for (int i = 0; i < 8; ++i) {
    const FlightReferencePoint p = reference.At(t);
    EXPECT_LT((p.p_W - corners[i % 4]).norm(), 1e-9) << "corner " << i;
    EXPECT_LT(p.v_W.norm(), 1e-9);
    t += 1.875 * sides[i % 4] / config.rectangle.speed_m_s;
  }
  EXPECT_NEAR(t, reference.end_time_s(), 1e-9);
  for (double s = 0.3; s < reference.end_time_s(); s += 1.7) {
    ExpectConsistentDerivatives(reference, s);
  }
}

TEST(FlightReferenceTest, RoundRectangleKeepsItsSpeedAndCornerRadius) {
  const ReferenceConfig config = Rectangle("round");
  const Eigen::Vector3d first = RoundedRectangleStart(config.rectangle);
  EXPECT_LT((first - Eigen::Vector3d(-2.0, -0.975, 1.0)).norm(), 1e-12);
  const FlightReference reference = MakeFlightReference(config, first);
  const double v = config.rectangle.speed_m_s, r = config.rectangle.corner_radius_m;
  bool saw_corner = false;
  for (double t = config.settle_s + 3.0; t < reference.end_time_s() - 3.0; t += 0.05) {
    const FlightReferencePoint p = reference.At(t);
    EXPECT_NEAR(p.v_W.norm(), v, 1e-9) << "t = " << t;  // cruise between the ramps
    const double a = p.a_W.norm();
    // Straight sides: no acceleration; arcs: centripetal v^2 / r.
    EXPECT_TRUE(a < 1e-9 || std::fabs(a - v * v / r) < 1e-9) << "t = " << t << " a = " << a;
    saw_corner = saw_corner || a > 1e-3;
    // Inside the rectangle's outline, never beyond it.
    EXPECT_GE(p.p_W.x(), -2.4 - 1e-9);
    EXPECT_LE(p.p_W.x(), 2.4 + 1e-9);
    EXPECT_GE(p.p_W.y(), -0.975 - 1e-9);
    EXPECT_LE(p.p_W.y(), 0.975 + 1e-9);
  }
  EXPECT_TRUE(saw_corner);
  EXPECT_LT(reference.At(reference.end_time_s()).v_W.norm(), 1e-9);
  EXPECT_LT((reference.At(reference.end_time_s()).p_W - first).norm(), 1e-9);  // back home
  for (double s = 0.3; s < reference.end_time_s(); s += 1.3) {
    ExpectConsistentDerivatives(reference, s);
  }
}

TEST(FlightReferenceTest, TakeOffClimbsStraightUpBeforeMovingLevel) {
  ReferenceConfig config;
  config.kind = "hover";
  config.hover_position = Eigen::Vector3d(2.0, 0.0, 1.0);
  const FlightReference reference = MakeFlightReference(config, Eigen::Vector3d(0, 0, 0.2));
  const double climb = 1.875 * 0.8 / config.takeoff_speed_m_s;
  for (double t = 0.0; t <= climb; t += 0.1) {
    EXPECT_NEAR(reference.At(t).p_W.x(), 0.0, 1e-12);
  }
  EXPECT_LT((reference.At(climb).p_W - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  EXPECT_LT((reference.At(1e3).p_W - config.hover_position).norm(), 1e-12);
}

TEST(FlightReferenceTest, WaypointsAreVisitedAndHeld) {
  ReferenceConfig config;
  config.kind = "waypoints";
  config.settle_s = 0.0;
  config.waypoints.points = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1),
                             Eigen::Vector3d(1, 1, 2)};
  config.waypoints.hold_s = 1.0;
  const FlightReference reference = MakeFlightReference(config, Eigen::Vector3d(0, 0, 1));
  const double leg1 = 1.875 * 1.0 / config.waypoints.speed_m_s;
  EXPECT_LT((reference.At(leg1 + 0.5).p_W - Eigen::Vector3d(1, 0, 1)).norm(), 1e-12);
  EXPECT_LT((reference.At(1e3).p_W - Eigen::Vector3d(1, 1, 2)).norm(), 1e-12);
}

TEST(FlightReferenceTest, HandheldKindIsNotAFlownReference) {
  ReferenceConfig config;
  config.kind = "handheld";
  EXPECT_THROW(MakeFlightReference(config, Eigen::Vector3d::Zero()), ConfigError);
}

}  // namespace
}  // namespace dve
