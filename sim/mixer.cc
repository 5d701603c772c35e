#include "sim/mixer.h"

#include <Eigen/LU>
#include <algorithm>

namespace lander::sim {

Mixer::Mixer(const VehicleOptions& vehicle)
    : thrust_min_(vehicle.thrust_min), thrust_max_(vehicle.thrust_max) {
  const RotorLayout layout = RotorLayout::QuadX(vehicle.arm_length);
  for (int i = 0; i < kRotorCount; ++i) {
    const Eigen::Vector2d& r = layout.position_B[i];
    allocation_(0, i) = 1.0;
    allocation_(1, i) = r.y();   // tau_x = y F
    allocation_(2, i) = -r.x();  // tau_y = -x F
    allocation_(3, i) = layout.reaction_sign[i] * vehicle.yaw_moment_coefficient;
  }
  allocation_inverse_ = allocation_.inverse();
}

Eigen::Vector4d Mixer::Wrench(const RotorThrusts& thrusts) const {
  return allocation_ * Eigen::Map<const Eigen::Vector4d>(thrusts.data());
}

MixResult Mixer::Mix(double collective_thrust, const Eigen::Vector3d& torque_B) const {
  MixResult result;
  const Eigen::Vector4d u_collective =
      allocation_inverse_.col(0) *
      std::clamp(collective_thrust, 4.0 * thrust_min_, 4.0 * thrust_max_);
  Eigen::Vector4d u_roll_pitch =
      allocation_inverse_.col(1) * torque_B.x() + allocation_inverse_.col(2) * torque_B.y();
  const Eigen::Vector4d u_yaw = allocation_inverse_.col(3) * torque_B.z();

  // roll/pitch alone must fit the thrust range; if its spread is too wide, scale it down
  const double range = thrust_max_ - thrust_min_;
  const double spread = u_roll_pitch.maxCoeff() - u_roll_pitch.minCoeff();
  if (spread > range) {
    result.roll_pitch_scale = range / spread;
    u_roll_pitch *= result.roll_pitch_scale;
  }

  // then move the collective until every rotor is inside the range
  Eigen::Vector4d u = u_collective + u_roll_pitch;
  const double over = u.maxCoeff() - thrust_max_;
  const double under = thrust_min_ - u.minCoeff();
  if (over > 0.0) {
    u.array() -= over;
    result.collective_shifted = true;
  } else if (under > 0.0) {
    u.array() += under;
    result.collective_shifted = true;
  }

  // yaw takes whatever headroom is left: the largest s in [0, 1] keeping u + s u_yaw in range
  double s = 1.0;
  for (int i = 0; i < kRotorCount; ++i) {
    if (u_yaw[i] > 0.0) s = std::min(s, (thrust_max_ - u[i]) / u_yaw[i]);
    if (u_yaw[i] < 0.0) s = std::min(s, (thrust_min_ - u[i]) / u_yaw[i]);
  }
  result.yaw_scale = std::max(s, 0.0);
  u += result.yaw_scale * u_yaw;

  for (int i = 0; i < kRotorCount; ++i) {
    // rounding can leave a rotor a few ulps outside
    result.thrusts[i] = std::clamp(u[i], thrust_min_, thrust_max_);
  }
  return result;
}

}  // namespace lander::sim
