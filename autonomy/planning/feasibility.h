#pragma once

#include <string>
#include <vector>

#include "autonomy/planning/minimum_snap.h"
#include "autonomy/planning/polynomial_trajectory.h"

namespace lander::planning {

constexpr double kGravity = 9.81;  // m/s^2

// the vehicle's limits, checked through differential flatness (Mellinger and Kumar 2011): the
// thrust vector is f = m (a + g e_z), so thrust is |f| and tilt the angle between f and e_z
struct FeasibilityOptions {
  double mass = 2.4;              // kg, the paper's DJI M100 class vehicle
  double max_thrust = 60.0;       // N, four rotors at 15 N
  double thrust_fraction = 0.8;   // of max_thrust the reference may use; the rest is for control
  double min_thrust = 2.0;        // N, four rotors at idle (0.5 N): no commanded free fall
  double max_speed = 5.0;         // m/s
  double max_acceleration = 4.0;  // m/s^2, |a|
  double max_tilt = 0.6;          // rad (~34 deg), between the thrust vector and e_z
  double check_interval = 0.01;   // s, sampling of the check
  double stretch_step = 1.1;      // factor applied to all segment times per stretch
  int max_stretch_steps = 60;     // stretches before giving up

  std::string Validate() const;
};

struct FeasibilityReport {
  bool feasible = false;
  std::string violation;           // the first limit broken and when, "" when feasible
  double peak_speed = 0.0;         // m/s
  double peak_acceleration = 0.0;  // m/s^2
  double peak_thrust = 0.0;        // N
  double lowest_thrust = 0.0;      // N
  double peak_tilt = 0.0;          // rad
};

FeasibilityReport CheckFeasibility(const PolynomialTrajectory& trajectory,
                                   const FeasibilityOptions& options);

struct StretchResult {
  bool ok = false;
  std::string message;
  std::vector<double> times;  // s, the feasible segment times
  MinimumSnapSolution solution;
  FeasibilityReport report;
  double factor = 1.0;  // the uniform stretch applied to the given times
};

// scales every segment time by the same factor until the minimum-snap trajectory is feasible
// (Richter, Bry and Roy 2016: a uniform stretch keeps the relative times optimal). the first factor
// comes straight from the peaks (speed scales as 1/factor, acceleration as 1/factor^2 for a
// pure rescaling); thrust and tilt, which carry gravity, then need stretch_step iterations.
StretchResult StretchUntilFeasible(const MinimumSnapProblem& problem,
                                   const std::vector<double>& times, double start_time,
                                   const FeasibilityOptions& options);

}  // namespace lander::planning
