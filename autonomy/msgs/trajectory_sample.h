#pragma once

#include <Eigen/Core>

namespace lander::msgs {

// a reference trajectory evaluated at one instant: what the planner gives the controller.
struct TrajectorySample {
  double t = 0.0;                                 // s, sim time
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  // m/s^2
  Eigen::Vector3d j_W = Eigen::Vector3d::Zero();  // m/s^3
  double yaw = 0.0;                               // rad, heading of x_B from east, CCW
};

}  // namespace lander::msgs
