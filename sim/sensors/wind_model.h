#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "core/random_stream.h"

namespace lander::sim {

// steady wind plus gusts whose strength scales with the wind speed (a turbulence-intensity model)
struct WindOptions {
  Eigen::Vector3d steady_W = Eigen::Vector3d::Zero();  // m/s, mean wind velocity in W (ENU)
  double gust_intensity = 0.15;     // 1, per-axis gust 1-sigma / |steady_W|; calm air has no gusts
  double gust_time_constant = 1.5;  // s, correlation time of the gusts

  // "" when valid, else the first offending field
  std::string Validate() const;
};

// the air velocity around the vehicle; the simulator turns it into an external (drag) force.
// gusts are a first-order gauss-markov process per axis, started from its stationary distribution.
class WindModel {
 public:
  // throws std::invalid_argument if the options are invalid
  WindModel(const WindOptions& options, uint64_t seed);

  // advance the gusts by dt seconds and return the wind velocity in W (m/s)
  Eigen::Vector3d Step(double dt);

  // the present wind velocity in W (m/s)
  Eigen::Vector3d velocity_W() const { return options_.steady_W + gust_W_; }

  const WindOptions& options() const { return options_; }

 private:
  WindOptions options_;
  RandomStream random_;
  double gust_sigma_;       // m/s, stationary per-axis 1-sigma of the gusts
  Eigen::Vector3d gust_W_;  // m/s
};

}  // namespace lander::sim
