#pragma once

#include <Eigen/Core>
#include <array>

#include "sim/vehicle_options.h"

namespace lander::sim {

constexpr int kRotorCount = 4;
using RotorThrusts = std::array<double, kRotorCount>;  // N, one per rotor, PX4 quad-X order

// where each rotor sits and which way it spins (see VehicleOptions for the order).
struct RotorLayout {
  std::array<Eigen::Vector2d, kRotorCount> position_B;  // m, rotor axis in the body x-y plane
  // +1 for a CW rotor (viewed from above), whose reaction torque on the body is +z;
  // −1 for a CCW rotor
  std::array<double, kRotorCount> reaction_sign;

  static RotorLayout QuadX(double arm_length);
};

}  // namespace lander::sim
