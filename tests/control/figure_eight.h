#pragma once

#include <cmath>

#include "autonomy/control/trajectory_sampler.h"

namespace lander::control::testing {

// a horizontal figure-eight x = A sin(theta), y = B sin(2 theta) about `centre`, whose phase
// rate ramps smoothly (quintic) from 0 to omega over `ramp` seconds from t0, so it starts at rest
struct FigureEight {
  Eigen::Vector3d centre = Eigen::Vector3d(0, 0, 3);  // m
  double A = 6.0;                                     // m
  double B = 3.0;                                     // m
  double omega = 0.35;  // rad/s, phase rate after the ramp: mean speed 2.04 m/s
  double t0 = 0.0;      // s
  double ramp = 4.0;    // s

  double Period() const { return 2.0 * M_PI / omega; }  // s, after the ramp

  msgs::TrajectorySample operator()(double t) const {
    // phase and its first three derivatives
    double th, th1, th2, th3;
    const double tau = (t - t0) / ramp;
    if (tau <= 0.0) {
      th = th1 = th2 = th3 = 0.0;
    } else if (tau < 1.0) {
      const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau;
      th = omega * ramp * (2.5 * t4 - 3.0 * t4 * tau + t4 * t2);
      th1 = omega * (10.0 * t3 - 15.0 * t4 + 6.0 * t4 * tau);
      th2 = omega / ramp * (30.0 * t2 - 60.0 * t3 + 30.0 * t4);
      th3 = omega / (ramp * ramp) * (60.0 * tau - 180.0 * t2 + 120.0 * t3);
    } else {
      th = omega * ramp * 0.5 + omega * (t - t0 - ramp);
      th1 = omega;
      th2 = th3 = 0.0;
    }
    const double s1 = std::sin(th), c1 = std::cos(th), s2 = std::sin(2 * th), c2 = std::cos(2 * th);
    const Eigen::Vector3d d1(A * c1, 2 * B * c2, 0);    // d p / d theta
    const Eigen::Vector3d d2(-A * s1, -4 * B * s2, 0);  // d^2 p / d theta^2
    const Eigen::Vector3d d3(-A * c1, -8 * B * c2, 0);
    msgs::TrajectorySample s;
    s.t = t;
    s.p_W = centre + Eigen::Vector3d(A * s1, B * s2, 0);
    s.v_W = th1 * d1;
    s.a_W = th2 * d1 + th1 * th1 * d2;
    s.j_W = th3 * d1 + 3 * th1 * th2 * d2 + th1 * th1 * th1 * d3;
    return s;
  }
};

}  // namespace lander::control::testing
