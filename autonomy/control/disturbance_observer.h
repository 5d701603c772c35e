#pragma once

#include <Eigen/Core>
#include <string>

namespace lander::control {

struct DisturbanceObserverOptions {
  double time_constant = 0.4;    // s, low-pass on the unexplained acceleration
  double max_disturbance = 4.0;  // m/s^2, bound on the estimate's norm (anti-windup)

  std::string Validate() const;
};

// offset-free MPC: runs the MPC's lag model on the commands it was given, and estimates the
// constant acceleration (drag, wind, thrust error, ground contact) that the measured velocity
// shows beyond the model. the MPC plans with both.
class DisturbanceObserver {
 public:
  // lag_time_constant: s per axis, the MPC model's (MpcOptions::time_constant)
  DisturbanceObserver(const DisturbanceObserverOptions& options,
                      const Eigen::Vector3d& lag_time_constant);

  void Reset();

  // one cycle: over dt seconds the command command_W (m/s^2) was held and the velocity went to
  // v_W (m/s). returns the acceleration the model and the previous estimate did not explain
  // (m/s^2; zero on the first call, which only stores the velocity)
  Eigen::Vector3d Update(double dt, const Eigen::Vector3d& v_W, const Eigen::Vector3d& command_W);

  const Eigen::Vector3d& disturbance_W() const { return disturbance_W_; }  // m/s^2
  const Eigen::Vector3d& achieved_W() const { return achieved_W_; }        // m/s^2, lag state

 private:
  DisturbanceObserverOptions options_;
  Eigen::Vector3d tau_;
  bool initialised_ = false;
  Eigen::Vector3d v_previous_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d disturbance_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d achieved_W_ = Eigen::Vector3d::Zero();
};

}  // namespace lander::control
