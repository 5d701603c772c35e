#pragma once

#include <Eigen/Core>

#include "sim/rotor_layout.h"

namespace lander::sim {

// what the mixer could not give: 1 means the demand was met on that axis.
struct MixResult {
  RotorThrusts thrusts{};           // N, each in [thrust_min, thrust_max]
  double roll_pitch_scale = 1.0;    // share of the roll/pitch torque delivered
  double yaw_scale = 1.0;           // share of the yaw torque delivered
  bool collective_shifted = false;  // collective thrust moved to make room for roll/pitch
};

// maps collective thrust and body torque to rotor thrusts for the quad-X layout.
// saturation priority: roll/pitch first (they keep the vehicle upright), then collective
// thrust, and yaw authority gives way first.
class Mixer {
 public:
  explicit Mixer(const VehicleOptions& vehicle);

  MixResult Mix(double collective_thrust, const Eigen::Vector3d& torque_B) const;

  // the wrench [thrust, tau_x, tau_y, tau_z] that the given rotor thrusts produce
  Eigen::Vector4d Wrench(const RotorThrusts& thrusts) const;

 private:
  Eigen::Matrix4d allocation_;          // rotor thrusts -> wrench
  Eigen::Matrix4d allocation_inverse_;  // wrench -> rotor thrusts
  double thrust_min_;
  double thrust_max_;
};

}  // namespace lander::sim
