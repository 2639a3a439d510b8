#include "sim/control/handheld_path.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "estimator/core/assert.h"
#include "sim/control/time_jet.h"

namespace dve {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

}  // namespace

CubicSpline::CubicSpline(std::vector<double> knots_s, std::vector<double> values,
                         double start_slope, double end_slope)
    : knots_(std::move(knots_s)), values_(std::move(values)) {
  const int n = static_cast<int>(knots_.size());
  DVE_DEMAND(n >= 2 && static_cast<int>(values_.size()) == n);
  // Second derivatives M from the C2 conditions at inner knots and the end slopes.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b(n);
  auto h = [this](int i) { return knots_[i + 1] - knots_[i]; };
  auto secant = [&](int i) { return (values_[i + 1] - values_[i]) / h(i); };
  a(0, 0) = 2.0 * h(0);
  a(0, 1) = h(0);
  b(0) = 6.0 * (secant(0) - start_slope);
  for (int i = 1; i + 1 < n; ++i) {
    a(i, i - 1) = h(i - 1);
    a(i, i) = 2.0 * (h(i - 1) + h(i));
    a(i, i + 1) = h(i);
    b(i) = 6.0 * (secant(i) - secant(i - 1));
  }
  a(n - 1, n - 2) = h(n - 2);
  a(n - 1, n - 1) = 2.0 * h(n - 2);
  b(n - 1) = 6.0 * (end_slope - secant(n - 2));
  const Eigen::VectorXd m = a.partialPivLu().solve(b);
  second_.assign(m.data(), m.data() + n);
}

void CubicSpline::Evaluate(double t, double& value, double& slope, double& curvature) const {
  t = std::clamp(t, knots_.front(), knots_.back());
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t);
  const int i = std::clamp(static_cast<int>(it - knots_.begin()) - 1, 0,
                           static_cast<int>(knots_.size()) - 2);
  const double h = knots_[i + 1] - knots_[i];
  const double a = knots_[i + 1] - t;
  const double b = t - knots_[i];
  const double m0 = second_[i], m1 = second_[i + 1];
  const double c0 = values_[i] / h - m0 * h / 6.0;
  const double c1 = values_[i + 1] / h - m1 * h / 6.0;
  value = (m0 * a * a * a + m1 * b * b * b) / (6.0 * h) + c0 * a + c1 * b;
  slope = (-m0 * a * a + m1 * b * b) / (2.0 * h) - c0 + c1;
  curvature = (m0 * a + m1 * b) / h;
}

HandheldPath::HandheldPath(const HandheldPathConfig& config) : config_(config) {
  const auto& w = config.waypoints;
  DVE_DEMAND(w.size() >= 2);
  std::vector<double> knots{0.0};
  for (std::size_t i = 1; i < w.size(); ++i) {
    knots.push_back(knots.back() +
                    (w[i].position - w[i - 1].position).norm() / config.walking_speed_m_s);
  }
  spline_duration_s_ = knots.back();
  ramp_s_ = std::min(config.ramp_s, spline_duration_s_);
  duration_s_ = spline_duration_s_ + ramp_s_;
  for (int axis = 0; axis < 4; ++axis) {
    std::vector<double> values;
    for (const auto& point : w) {
      values.push_back(axis < 3 ? point.position[axis] : point.yaw_deg * kDegToRad);
    }
    splines_.emplace_back(knots, values, 0.0, 0.0);
  }
}

KinematicSample HandheldPath::At(double t_s) const {
  const HandheldPathConfig& c = config_;
  // Outside the path the body rests at its ends.
  const double t = std::clamp(t_s, 0.0, duration_s_);
  const TimeJet time = (t_s > 0.0 && t_s < duration_s_) ? TimeJet{t, 1.0, 0.0}
                                                         : TimeJet::Constant(t);
  // The walker speeds up and slows down over ramp_s: the spline is followed at the rate
  // MinimumJerk(ramp progress), so speed, acceleration and jerk start and end at zero. Each ramp
  // lags the spline by ramp_s / 2, since the integral of MinimumJerk over [0, 1] is 1 / 2.
  const TimeJet up = (1.0 / ramp_s_) * time;
  const TimeJet down = (1.0 / ramp_s_) * (TimeJet::Constant(duration_s_) - time);
  TimeJet warp;
  if (up.v < 1.0) {
    warp = ramp_s_ * IntegratedMinimumJerk(up);
  } else if (down.v < 1.0) {
    warp = TimeJet::Constant(spline_duration_s_) - ramp_s_ * IntegratedMinimumJerk(down);
  } else {
    warp = time - TimeJet::Constant(0.5 * ramp_s_);
  }
  TimeJet base[4];
  for (int axis = 0; axis < 4; ++axis) {
    double value, slope, curvature;
    splines_[axis].Evaluate(warp.v, value, slope, curvature);
    base[axis] = {value, slope * warp.d, curvature * warp.d * warp.d + slope * warp.dd};
  }
  // The gait fades in and out with the same ramps.
  const TimeJet fade = MinimumJerk(up) * MinimumJerk(down);
  const double step = 2.0 * M_PI * c.step_frequency_hz;
  const TimeJet phase = step * time;                 // one bob per step
  const TimeJet stride = (0.5 * step) * time;        // one sway and wobble cycle per stride
  const TimeJet bob = c.bob_amplitude_m * (fade * Sin(phase));
  const TimeJet sway = c.sway_amplitude_m * (fade * Sin(stride));
  const TimeJet yaw = base[3] + (c.yaw_amplitude_deg * kDegToRad) *
                                    (fade * Sin(stride + TimeJet::Constant(0.7)));
  const TimeJet roll = (c.roll_amplitude_deg * kDegToRad) * (fade * Sin(stride));
  const TimeJet pitch = (c.pitch_amplitude_deg * kDegToRad) *
                        (fade * Sin(phase + TimeJet::Constant(1.3)));

  // Sway is along the walker's left, which turns with the path's yaw (not the wobble).
  const TimeJet left_x = -Sin(base[3]);
  const TimeJet left_y = Cos(base[3]);
  const TimeJet p[3] = {base[0] + sway * left_x, base[1] + sway * left_y, base[2] + bob};

  KinematicSample out;
  out.t_s = t_s;
  for (int i = 0; i < 3; ++i) {
    out.p_WB[i] = p[i].v;
    out.v_WB_W[i] = p[i].d;
    out.a_WB_W[i] = p[i].dd;
  }
  out.q_WB = Eigen::AngleAxisd(yaw.v, Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(pitch.v, Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(roll.v, Eigen::Vector3d::UnitX());
  // Body rates of Z-Y-X Euler angles; the jets of the angle rates give their derivative.
  const TimeJet roll_rate{roll.d, roll.dd, 0.0};
  const TimeJet pitch_rate{pitch.d, pitch.dd, 0.0};
  const TimeJet yaw_rate{yaw.d, yaw.dd, 0.0};
  const TimeJet r{roll.v, roll.d, 0.0};
  const TimeJet q{pitch.v, pitch.d, 0.0};
  const TimeJet w[3] = {roll_rate - Sin(q) * yaw_rate,
                        Cos(r) * pitch_rate + Sin(r) * Cos(q) * yaw_rate,
                        -(Sin(r) * pitch_rate) + Cos(r) * Cos(q) * yaw_rate};
  for (int i = 0; i < 3; ++i) {
    out.w_WB_B[i] = w[i].v;
    out.dw_WB_B[i] = w[i].d;
  }
  return out;
}

}  // namespace dve
