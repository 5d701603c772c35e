#pragma once

#include <Eigen/Core>

namespace lander::msgs {

// one GNSS position fix, already converted to the local ENU world frame W.
struct GpsFix {
  double t = 0.0;  // s, sim time of the fix

  // antenna position in W (m); meaningless when !valid
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();

  double sigma_horizontal = 0.0;  // m, 1-sigma of east and north, as the receiver reports it
  double sigma_vertical = 0.0;    // m, 1-sigma of up

  bool valid = false;  // false during a dropout: no satellites, no fix
};

}  // namespace lander::msgs
