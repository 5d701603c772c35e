#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "autonomy/msgs/mag_sample.h"
#include "core/random_stream.h"
#include "core/time_window.h"

namespace lander::sim {

// the earth's field where the vehicle flies, and how far the compass is off it. the field is a
// constant vector in W (ENU): horizontal towards magnetic north (+y_W with zero declination),
// dipping below the horizon by the inclination. defaults: central Europe (the paper's TCRH
// training site near Mosbach, Germany: about 48 uT, inclination 64 deg; NOAA WMM 2020).
struct MagOptions {
  double rate = 10.0;             // Hz, reading rate
  double field_strength = 48.0;   // uT, magnitude of the earth's field
  double inclination_deg = 64.0;  // deg, dip of the field below the horizon (northern hemisphere)
  // uT, 1-sigma white noise per axis and reading (e.g. 0.3 uT for an IST8310 or HMC5883L class
  // part): about 1 deg of heading noise per reading against the 21 uT horizontal field
  double noise_sigma = 0.3;
  // deg, the constant heading error of the compass: a declination that the vehicle's map of the
  // field does not have, and the hard-iron offset of the airframe's own currents and steel, as
  // a rotation of the measured field about z_W. +: a heading from this compass is this much
  // counter-clockwise of the true one
  double heading_error_deg = 0.0;
  std::vector<TimeWindow> dropouts;  // sim-time windows [start, end) with no reading

  std::string Validate() const;

  // uT, the true earth's field in W
  Eigen::Vector3d FieldW() const;
};

// a three-axis magnetometer on the body: the earth's field, turned by the constant heading error,
// seen in B, plus white noise; invalid during dropouts.
class MagModel {
 public:
  // throws std::invalid_argument if the options are invalid
  MagModel(const MagOptions& options, uint64_t seed);

  // one reading at sim time t of a body at attitude q_W_B
  msgs::MagSample Measure(double t, const Eigen::Quaterniond& q_W_B);

  const MagOptions& options() const { return options_; }

 private:
  MagOptions options_;
  RandomStream random_;
  Eigen::Vector3d measured_field_W_;  // uT, the field as the compass reads it (with its error)
};

}  // namespace lander::sim
