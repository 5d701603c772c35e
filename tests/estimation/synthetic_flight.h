#pragma once

// an analytic flight for estimator tests: position and attitude are smooth closed-form
// functions of time, so the true IMU readings follow exactly.
#include <Eigen/Geometry>
#include <cmath>

namespace lander::estimation::testing {

struct TruePose {
  Eigen::Vector3d p_W, v_W, a_W;
  Eigen::Quaterniond q_W_B;
  Eigen::Vector3d omega_B;
};

// a wandering figure over about 20 m with gentle attitude swings (z-y-x euler angles)
inline TruePose SyntheticFlight(double t) {
  const double w = 0.25;  // rad/s
  TruePose s;
  s.p_W = {8.0 * std::sin(w * t), 6.0 * std::sin(2 * w * t), 10.0 + 1.5 * std::sin(0.5 * w * t)};
  s.v_W = {8.0 * w * std::cos(w * t), 12.0 * w * std::cos(2 * w * t),
           0.75 * w * std::cos(0.5 * w * t)};
  s.a_W = {-8.0 * w * w * std::sin(w * t), -24.0 * w * w * std::sin(2 * w * t),
           -0.375 * w * w * std::sin(0.5 * w * t)};
  const double roll = 0.15 * std::sin(0.7 * t), roll_dot = 0.105 * std::cos(0.7 * t);
  const double pitch = 0.12 * std::sin(0.5 * t + 1.0), pitch_dot = 0.06 * std::cos(0.5 * t + 1.0);
  const double yaw = 0.8 * std::sin(0.1 * t), yaw_dot = 0.08 * std::cos(0.1 * t);
  s.q_W_B = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  // body rates of the z-y-x sequence
  s.omega_B = {roll_dot - yaw_dot * std::sin(pitch),
               pitch_dot * std::cos(roll) + yaw_dot * std::cos(pitch) * std::sin(roll),
               -pitch_dot * std::sin(roll) + yaw_dot * std::cos(pitch) * std::cos(roll)};
  return s;
}

inline Eigen::Vector3d TrueSpecificForce_B(const TruePose& s) {
  return s.q_W_B.inverse() * (s.a_W + Eigen::Vector3d(0, 0, 9.81));
}

}  // namespace lander::estimation::testing
