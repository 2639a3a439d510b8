#include "sim/control/flight_reference.h"

#include <algorithm>
#include <cmath>

#include "estimator/core/assert.h"
#include "sim/control/time_jet.h"

namespace dve {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// Peak speed of a rest-to-rest minimum-jerk move is 1.875 x its mean speed.
constexpr double kMinimumJerkPeakToMean = 1.875;

class MinimumJerkMove : public ReferenceSegment {
 public:
  MinimumJerkMove(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double peak_speed,
                  double yaw)
      : from_(from),
        delta_(to - from),
        duration_(kMinimumJerkPeakToMean * delta_.norm() / peak_speed),
        yaw_(yaw) {}
  double duration_s() const override { return duration_; }
  FlightReferencePoint At(double tau) const override {
    FlightReferencePoint point;
    point.yaw = yaw_;
    if (duration_ <= 0.0) {
      point.p_W = from_ + delta_;
      return point;
    }
    const TimeJet s = MinimumJerk(TimeJet{tau / duration_, 1.0 / duration_, 0.0});
    point.p_W = from_ + s.v * delta_;
    point.v_W = s.d * delta_;
    point.a_W = s.dd * delta_;
    return point;
  }

 private:
  Eigen::Vector3d from_, delta_;
  double duration_, yaw_;
};

class Hold : public ReferenceSegment {
 public:
  Hold(const Eigen::Vector3d& where, double duration, double yaw)
      : where_(where), duration_(duration), yaw_(yaw) {}
  double duration_s() const override { return duration_; }
  FlightReferencePoint At(double /*tau*/) const override {
    FlightReferencePoint point;
    point.p_W = where_;
    point.yaw = yaw_;
    return point;
  }

 private:
  Eigen::Vector3d where_;
  double duration_, yaw_;
};

// Closed planar loop of straight sides and quarter circles, by arc length from its start.
class RoundedRectangleLoop {
 public:
  explicit RoundedRectangleLoop(const RectangleConfig& c)
      : origin_(c.start), length_(c.length_m), width_(c.width_m), radius_(c.corner_radius_m) {
    const double sides[4] = {length_ - 2 * radius_, width_ - 2 * radius_, length_ - 2 * radius_,
                             width_ - 2 * radius_};
    const double arc = 0.5 * M_PI * radius_;
    for (int i = 0; i < 4; ++i) {
      pieces_[2 * i] = sides[i];
      pieces_[2 * i + 1] = arc;
    }
    total_ = 0.0;
    for (double piece : pieces_) total_ += piece;
  }
  double length() const { return total_; }
  Eigen::Vector3d Start() const { return origin_ + Eigen::Vector3d(radius_, 0.0, 0.0); }

  // Position, unit tangent and d(tangent)/ds at arc length s.
  void Evaluate(double s, Eigen::Vector3d& p, Eigen::Vector3d& dp, Eigen::Vector3d& ddp) const {
    s = std::fmod(s, total_);
    if (s < 0.0) s += total_;
    // Side i runs along heading i * 90 deg from its start point; the arc after it turns left.
    const double r = radius_;
    const Eigen::Vector3d side_starts[4] = {
        origin_ + Eigen::Vector3d(r, 0, 0), origin_ + Eigen::Vector3d(length_, r, 0),
        origin_ + Eigen::Vector3d(length_ - r, width_, 0),
        origin_ + Eigen::Vector3d(0, width_ - r, 0)};
    for (int i = 0; i < 4; ++i) {
      const double heading = 0.5 * M_PI * i;
      const Eigen::Vector3d t(std::cos(heading), std::sin(heading), 0.0);
      const Eigen::Vector3d left(-std::sin(heading), std::cos(heading), 0.0);
      if (s <= pieces_[2 * i]) {
        p = side_starts[i] + s * t;
        dp = t;
        ddp.setZero();
        return;
      }
      s -= pieces_[2 * i];
      if (s <= pieces_[2 * i + 1] || i == 3) {
        const Eigen::Vector3d centre = side_starts[i] + pieces_[2 * i] * t + r * left;
        const double angle = std::min(s, pieces_[2 * i + 1]) / r;  // turned so far [rad]
        const Eigen::Vector3d radial = -std::cos(angle) * left + std::sin(angle) * t;
        const Eigen::Vector3d tangent = std::cos(angle) * t + std::sin(angle) * left;
        p = centre + r * radial;
        dp = tangent;
        ddp = -radial / r;
        return;
      }
      s -= pieces_[2 * i + 1];
    }
    DVE_DEMAND(false);
  }

 private:
  Eigen::Vector3d origin_;
  double length_, width_, radius_;
  double pieces_[8];
  double total_;
};

class RoundedRectangle : public ReferenceSegment {
 public:
  // Speed-up and slow-down each last kRampSeconds and cover speed * kRampSeconds / 2 metres.
  static constexpr double kRampSeconds = 2.0;

  explicit RoundedRectangle(const RectangleConfig& c)
      : loop_(c), speed_(c.speed_m_s), yaw_(c.yaw_deg * kDegToRad) {
    distance_ = loop_.length() * c.laps;
    ramp_ = std::min(kRampSeconds, distance_ / speed_);  // short loops: shorter ramps
    cruise_ = (distance_ - speed_ * ramp_) / speed_;
  }
  double duration_s() const override { return 2.0 * ramp_ + cruise_; }
  FlightReferencePoint At(double tau) const override {
    // Arc length s(tau): the speed rises as speed * MinimumJerk(tau / ramp), stays, and falls
    // mirrored; each ramp covers speed * ramp / 2.
    double s, ds, dds;
    if (tau < ramp_) {
      const TimeJet x =
          ramp_ * speed_ * IntegratedMinimumJerk(TimeJet{tau / ramp_, 1.0 / ramp_, 0.0});
      s = x.v, ds = x.d, dds = x.dd;
    } else if (tau < ramp_ + cruise_) {
      s = 0.5 * speed_ * ramp_ + speed_ * (tau - ramp_);
      ds = speed_;
      dds = 0.0;
    } else {
      const double remaining = std::max(0.0, duration_s() - tau);
      const TimeJet x =
          ramp_ * speed_ * IntegratedMinimumJerk(TimeJet{remaining / ramp_, -1.0 / ramp_, 0.0});
      s = distance_ - x.v, ds = -x.d, dds = -x.dd;
    }
    Eigen::Vector3d p, dp, ddp;
    loop_.Evaluate(s, p, dp, ddp);
    FlightReferencePoint point;
    point.p_W = p;
    point.v_W = dp * ds;
    point.a_W = ddp * ds * ds + dp * dds;
    point.yaw = yaw_;
    return point;
  }

 private:
  RoundedRectangleLoop loop_;
  double speed_, yaw_;
  double distance_, ramp_, cruise_;
};

}  // namespace

std::unique_ptr<ReferenceSegment> MakeMinimumJerkMove(const Eigen::Vector3d& from,
                                                      const Eigen::Vector3d& to, double peak_speed,
                                                      double yaw) {
  return std::make_unique<MinimumJerkMove>(from, to, peak_speed, yaw);
}

std::unique_ptr<ReferenceSegment> MakeHold(const Eigen::Vector3d& where, double duration,
                                           double yaw) {
  return std::make_unique<Hold>(where, duration, yaw);
}

std::unique_ptr<ReferenceSegment> MakeRoundedRectangle(const RectangleConfig& rectangle) {
  return std::make_unique<RoundedRectangle>(rectangle);
}

Eigen::Vector3d RoundedRectangleStart(const RectangleConfig& rectangle) {
  return RoundedRectangleLoop(rectangle).Start();
}

void FlightReference::Append(std::unique_ptr<ReferenceSegment> segment) {
  start_times_s_.push_back(end_time_s_);
  end_time_s_ += segment->duration_s();
  segments_.push_back(std::move(segment));
}

FlightReferencePoint FlightReference::At(double t_s) const {
  DVE_DEMAND(!segments_.empty());
  // The segment that contains t (the last one that started at or before it).
  const auto it = std::upper_bound(start_times_s_.begin(), start_times_s_.end(), t_s);
  std::size_t i = it == start_times_s_.begin() ? 0 : (it - start_times_s_.begin()) - 1;
  const ReferenceSegment& segment = *segments_[i];
  const double tau = std::clamp(t_s - start_times_s_[i], 0.0, segment.duration_s());
  return segment.At(tau);
}

FlightReference MakeFlightReference(const ReferenceConfig& reference,
                                    const Eigen::Vector3d& start_p_WB) {
  FlightReference out;
  const Eigen::Vector3d& from = start_p_WB;
  // Take-off climbs straight up to the first point's altitude, then moves level to it, so a
  // vehicle starting on the floor clears what stands beside it.
  auto take_off_to = [&](const Eigen::Vector3d& first, double yaw) {
    const Eigen::Vector3d above(from.x(), from.y(), std::max(from.z(), first.z()));
    out.Append(MakeMinimumJerkMove(from, above, reference.takeoff_speed_m_s, yaw));
    out.Append(MakeMinimumJerkMove(above, first, reference.takeoff_speed_m_s, yaw));
    out.Append(MakeHold(first, reference.settle_s, yaw));
  };

  if (reference.kind == "hover") {
    const double yaw = reference.hover_yaw_deg * kDegToRad;
    take_off_to(reference.hover_position, yaw);
  } else if (reference.kind == "rectangle") {
    const RectangleConfig& r = reference.rectangle;
    const double yaw = r.yaw_deg * kDegToRad;
    if (r.corner == "round") {
      take_off_to(RoundedRectangleStart(r), yaw);
      out.Append(MakeRoundedRectangle(r));
    } else {
      const Eigen::Vector3d corners[4] = {r.start, r.start + Eigen::Vector3d(r.length_m, 0, 0),
                                          r.start + Eigen::Vector3d(r.length_m, r.width_m, 0),
                                          r.start + Eigen::Vector3d(0, r.width_m, 0)};
      take_off_to(corners[0], yaw);
      for (int lap = 0; lap < r.laps; ++lap) {
        for (int i = 0; i < 4; ++i) {
          out.Append(MakeMinimumJerkMove(corners[i], corners[(i + 1) % 4], r.speed_m_s, yaw));
        }
      }
    }
  } else if (reference.kind == "waypoints") {
    const WaypointListConfig& w = reference.waypoints;
    const double yaw = w.yaw_deg * kDegToRad;
    take_off_to(w.points.front(), yaw);
    for (std::size_t i = 1; i < w.points.size(); ++i) {
      out.Append(MakeMinimumJerkMove(w.points[i - 1], w.points[i], w.speed_m_s, yaw));
      out.Append(MakeHold(w.points[i], w.hold_s, yaw));
    }
  } else {
    throw ConfigError("reference.kind", "'" + reference.kind + "' is not a flown reference");
  }
  return out;
}

}  // namespace dve
