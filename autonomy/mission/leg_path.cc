#include "autonomy/mission/leg_path.h"

#include <algorithm>
#include <cmath>

namespace lander::mission {

LegPath::LegPath(const Eigen::Vector3d& start_W, double start_time, const std::vector<Leg>& legs,
                 double max_acceleration, double yaw)
    : start_W_(start_W), start_time_(start_time), yaw_(yaw) {
  Eigen::Vector3d from = start_W;
  double t = start_time;
  num_legs_ = static_cast<int>(legs.size());
  for (int i = 0; i < num_legs_; ++i) {
    const Leg& leg = legs[i];
    Segment s;
    s.leg = i;
    s.from_W = from;
    s.to_W = leg.end_W;
    s.length = (leg.end_W - from).norm();
    from = leg.end_W;
    if (!(s.length > 1e-9)) continue;
    s.accel = max_acceleration;
    // trapezoid, or a triangle when the leg is too short to reach the cruise speed
    s.speed = std::min(leg.speed, std::sqrt(s.length * s.accel));
    s.ramp = s.speed / s.accel;
    s.duration = 2.0 * s.ramp + (s.length - s.speed * s.ramp) / s.speed;
    s.t0 = t;
    t += s.duration;
    segments_.push_back(s);
  }
}

double LegPath::end_time() const {
  return segments_.empty() ? start_time_ : segments_.back().t0 + segments_.back().duration;
}

Eigen::Vector3d LegPath::end_W() const {
  return segments_.empty() ? start_W_ : segments_.back().to_W;
}

double LegPath::Length() const {
  double length = 0.0;
  for (const Segment& s : segments_) length += s.length;
  return length;
}

int LegPath::LegAt(double t) const {
  for (const Segment& s : segments_) {
    if (t < s.t0 + s.duration) return s.leg;
  }
  return num_legs_;
}

msgs::TrajectorySample LegPath::Sample(double t) const {
  msgs::TrajectorySample out;
  out.t = t;
  out.yaw = yaw_;
  out.p_W = start_W_;
  if (segments_.empty() || t <= segments_.front().t0) {
    if (!segments_.empty()) out.p_W = segments_.front().from_W;
    return out;
  }
  // the segment holding t (the last one past the end)
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double time, const Segment& s) { return time < s.t0; });
  const Segment& s = *(it - 1);
  const double tau = std::clamp(t - s.t0, 0.0, s.duration);
  const Eigen::Vector3d dir = (s.to_W - s.from_W) / s.length;
  double dist = 0.0, speed = 0.0, accel = 0.0;
  if (tau < s.ramp) {
    dist = 0.5 * s.accel * tau * tau;
    speed = s.accel * tau;
    accel = s.accel;
  } else if (tau <= s.duration - s.ramp) {
    dist = 0.5 * s.accel * s.ramp * s.ramp + s.speed * (tau - s.ramp);
    speed = s.speed;
  } else {
    const double left = s.duration - tau;
    dist = s.length - 0.5 * s.accel * left * left;
    speed = s.accel * left;
    accel = tau < s.duration ? -s.accel : 0.0;
  }
  out.p_W = s.from_W + dir * std::min(dist, s.length);
  out.v_W = dir * speed;
  out.a_W = dir * accel;
  return out;
}

std::vector<Eigen::Vector3d> LawnMowerCorners(const Eigen::Vector2d& min_W,
                                              const Eigen::Vector2d& max_W, double z,
                                              double lane_spacing) {
  const double width = max_W.y() - min_W.y();
  const int lanes = width > 0.0 ? static_cast<int>(std::ceil(width / lane_spacing - 1e-9)) + 1 : 1;
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < lanes; ++i) {
    const double y = lanes > 1 ? min_W.y() + width * i / (lanes - 1) : min_W.y();
    const bool forward = i % 2 == 0;
    corners.emplace_back(forward ? min_W.x() : max_W.x(), y, z);
    corners.emplace_back(forward ? max_W.x() : min_W.x(), y, z);
  }
  return corners;
}

}  // namespace lander::mission
