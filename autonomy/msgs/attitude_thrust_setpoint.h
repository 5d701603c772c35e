#pragma once

#include <Eigen/Geometry>

namespace lander::msgs {

// what the vehicle's flight controller accepts (at up to 100 Hz): a desired attitude or desired
// body rates, each with a collective thrust. it holds the last setpoint until the next arrives.
struct AttitudeThrustSetpoint {
  enum class Mode {
    kAttitude,   // track q_W_B; body_rates_B is ignored
    kBodyRates,  // track body_rates_B; q_W_B is ignored
    kMotorsOff,  // all rotors stopped (after touchdown, or to cut the motors)
  };

  // s, sim time the setpoint reaches the flight controller: it takes effect at the first control
  // cycle at or after it (the on-board computer's compute time and link come before)
  double t = 0.0;
  Mode mode = Mode::kMotorsOff;

  // desired attitude: maps vectors from B into W (ENU world, FLU body)
  Eigen::Quaterniond q_W_B = Eigen::Quaterniond::Identity();

  // desired angular rate of B relative to W, expressed in B (rad/s)
  Eigen::Vector3d body_rates_B = Eigen::Vector3d::Zero();

  // desired collective thrust along +z_B, sum over all rotors (N)
  double thrust = 0.0;
};

}  // namespace lander::msgs
