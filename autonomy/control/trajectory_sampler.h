#pragma once

#include <Eigen/Core>
#include <functional>

#include "autonomy/msgs/trajectory_sample.h"

namespace lander::control {

// a reference trajectory: its sample at any sim time t (s). the planner's trajectories are
// sampled this way; so are the controller's own hold and descent references.
using TrajectorySampler = std::function<msgs::TrajectorySample(double t)>;

// standing still at p_W with heading yaw (rad)
inline TrajectorySampler HoldSampler(const Eigen::Vector3d& p_W, double yaw) {
  return [p_W, yaw](double t) {
    msgs::TrajectorySample s;
    s.t = t;
    s.p_W = p_W;
    s.yaw = yaw;
    return s;
  };
}

}  // namespace lander::control
