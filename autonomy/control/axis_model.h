#pragma once

#include <Eigen/Core>
#include <vector>

namespace lander::control {

// one translational axis as the MPC sees it: state s = (position, velocity, achieved
// acceleration), input u = commanded acceleration, reached through a first-order lag of time
// constant tau, plus a constant disturbance acceleration d that bypasses the lag:
//   p' = v,  v' = a + d,  a' = (u - a) / tau   (tau = 0: a = u, a double integrator)
struct AxisModel {
  Eigen::Matrix3d A;  // s_{k+1} = A s_k + B u_k + E d, exact for u and d held over the step
  Eigen::Vector3d B;
  Eigen::Vector3d E;
};

// zero-order-hold discretisation over one step of `step` seconds
AxisModel DiscretizeAxis(double time_constant, double step);

// the model rolled out over a move-blocked horizon ("condensed"): stacked states s_1..s_N
// (rows 3(k-1) + 0, 1, 2 are p_k, v_k, a_k) as an affine function of the initial state, the
// block inputs U and the disturbance:  S = Phi s_0 + Gamma U + Psi d
struct AxisPrediction {
  Eigen::MatrixXd Phi;    // 3N x 3
  Eigen::MatrixXd Gamma;  // 3N x blocks
  Eigen::VectorXd Psi;    // 3N
};

AxisPrediction Condense(const AxisModel& model, const std::vector<int>& block_lengths);

}  // namespace lander::control
