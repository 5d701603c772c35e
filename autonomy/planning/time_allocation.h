#pragma once

#include <string>
#include <vector>

#include "autonomy/planning/minimum_snap.h"

namespace lander::planning {

// segment times by nonlinear optimisation (Richter, Bry and Roy 2016; the paper,
// section III-D): minimise J(T) = snap cost(T) + time_penalty * sum(T) over the segment times
struct TimeAllocationOptions {
  // k_T, (m^2/s^7) per s: trades snap against total time. snap falls as T^-7, so a rest-to-rest
  // piece of length L settles at T = (7 * 100800 L^2 / k_T)^(1/8): 50 gives ~6 s for 10 m,
  // ~8 s for 30 m; the feasibility check then stretches to the vehicle's limits
  double time_penalty = 50.0;
  double min_segment_time = 0.1;   // s, lower bound of every segment time
  double max_segment_time = 60.0;  // s, upper bound of every segment time
  // the initial guess: a trapezoidal speed profile at these peaks per segment
  double initial_speed = 2.0;         // m/s
  double initial_acceleration = 1.0;  // m/s^2
  int max_evaluations = 400;          // cost evaluations NLopt may spend
  double relative_tolerance = 1e-5;   // NLopt ftol_rel on the cost

  std::string Validate() const;
};

struct TimeAllocationResult {
  bool ok = false;
  std::string message;
  std::vector<double> initial_times;  // s, the guess the optimisation started from
  std::vector<double> times;          // s, optimised
  double initial_cost = 0.0;          // J at initial_times
  double cost = 0.0;                  // J at times
  int evaluations = 0;
};

// J(T) for the problem: snap cost plus time penalty; +infinity when the QP fails
double TimeAllocationCost(const MinimumSnapProblem& problem, const std::vector<double>& times,
                          double time_penalty);

// the trapezoidal-profile guess, one time per segment
std::vector<double> InitialSegmentTimes(const MinimumSnapProblem& problem,
                                        const TimeAllocationOptions& options);

// NLopt's Subplex (LN_SBPLX, derivative free) over log T: the log keeps every time positive and
// makes the steep T^-7 cost evenly scaled. deterministic: no random restarts.
TimeAllocationResult OptimiseSegmentTimes(const MinimumSnapProblem& problem,
                                          const TimeAllocationOptions& options);

}  // namespace lander::planning
