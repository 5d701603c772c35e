#pragma once

#include <Eigen/Core>

namespace lander::msgs {

// one three-axis magnetometer (compass) reading.
struct MagSample {
  double t = 0.0;  // s, sim time of the reading

  // the magnetic flux density in B (uT); meaningless when !valid
  Eigen::Vector3d field_B = Eigen::Vector3d::Zero();

  // uT, 1-sigma white noise per axis, as the sensor's datasheet states it
  double sigma = 0.0;

  bool valid = false;  // false during a dropout (a saturated or disconnected sensor)
};

}  // namespace lander::msgs
