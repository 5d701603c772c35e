#pragma once

#include <cmath>
#include <vector>

#include "autonomy/control/trajectory_sampler.h"

namespace lander::control::testing {

// a hand-made reference: straight segments between waypoints, each flown with quintic
// (minimum-jerk) timing from rest to rest, starting at t0. a stand-in for the planner's
// trajectory until the closed-loop landing test uses the planner itself.
struct RestToRestSegments {
  std::vector<Eigen::Vector3d> waypoints_W;  // m, at least two
  std::vector<double> durations;             // s, one per segment
  double t0 = 0.0;                           // s
  double yaw = 0.0;                          // rad

  // s per segment so the peak speed (1.875 length / duration) is `speed` (m/s)
  static std::vector<double> DurationsFor(const std::vector<Eigen::Vector3d>& waypoints,
                                          double speed) {
    std::vector<double> out;
    for (size_t i = 1; i < waypoints.size(); ++i) {
      out.push_back(1.875 * (waypoints[i] - waypoints[i - 1]).norm() / speed);
    }
    return out;
  }

  double End() const {
    double t = t0;
    for (double d : durations) t += d;
    return t;
  }

  msgs::TrajectorySample operator()(double t) const {
    msgs::TrajectorySample s;
    s.t = t;
    s.yaw = yaw;
    s.p_W = waypoints_W.front();
    double start = t0;
    for (size_t i = 0; i < durations.size(); ++i) {
      const double T = durations[i];
      const Eigen::Vector3d delta = waypoints_W[i + 1] - waypoints_W[i];
      if (t >= start + T) {
        s.p_W = waypoints_W[i + 1];
        start += T;
        continue;
      }
      if (t <= start) break;
      const double u = (t - start) / T, u2 = u * u, u3 = u2 * u;
      s.p_W = waypoints_W[i] + delta * (10 * u3 - 15 * u3 * u + 6 * u3 * u2);
      s.v_W = delta * (30 * u2 - 60 * u3 + 30 * u3 * u) / T;
      s.a_W = delta * (60 * u - 180 * u2 + 120 * u3) / (T * T);
      s.j_W = delta * (60 - 360 * u + 360 * u2) / (T * T * T);
      break;
    }
    return s;
  }
};

}  // namespace lander::control::testing
