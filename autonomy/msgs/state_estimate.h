#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lander::msgs {

// the on-board estimate of the vehicle's state: what the detector, mapping, planner and
// controller use (never ground truth). B is the FLU body frame, W the ENU world frame.
struct StateEstimate {
  double t = 0.0;  // s, sim time the estimate refers to

  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();              // m, body origin in W
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();              // m/s, body origin velocity in W
  Eigen::Quaterniond q_W_B = Eigen::Quaterniond::Identity();  // maps vectors from B into W
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();  // rad/s, bias-corrected gyro rate in B

  // 1-sigma uncertainties (diagonal of the covariance, square-rooted)
  Eigen::Vector3d sigma_p_W = Eigen::Vector3d::Zero();       // m
  Eigen::Vector3d sigma_v_W = Eigen::Vector3d::Zero();       // m/s
  Eigen::Vector3d sigma_attitude = Eigen::Vector3d::Zero();  // rad, small-angle error in B

  bool healthy = true;  // false when the filter has diverged or lost every aiding source
};

}  // namespace lander::msgs
