#pragma once

#include <Eigen/Core>
#include <vector>

#include "autonomy/planning/collision_checker.h"
#include "autonomy/planning/rrt_star.h"
#include "autonomy/planning/time_allocation.h"

namespace lander::planning::testing {

// the paper's comparison (fig. 7): RRT* whose steer function is itself a polynomial, so the
// tree's edges are the trajectory. states are (position, velocity) in R^6; an edge is the
// rest-jerk minimum-snap piece between two states, timed by the rest-to-rest optimum
// T = (7 * 100800 L^2 / k_T)^(1/8), costing snap + k_T T (the objective our time allocation
// minimises, so the two costs compare), valid when collision free and within speed and
// acceleration limits. for the benchmark only.
struct PolynomialSteerOptions {
  RrtStarOptions rrt;
  double time_penalty = TimeAllocationOptions{}.time_penalty;  // k_T
  double max_speed = 5.0;         // m/s, velocity bounds of the states and the edges' limit
  double max_acceleration = 4.0;  // m/s^2, the edges' limit
};

struct PolynomialSteerResult {
  bool solved = false;
  double cost = 0.0;      // sum over edges of snap + k_T T
  double duration = 0.0;  // s
  double length = 0.0;    // m, arc length
  double time = 0.0;      // s, wall clock
  int iterations = 0;
  int edges = 0;
};

PolynomialSteerResult PlanPolynomialSteer(const CollisionChecker& checker,
                                          const Eigen::Vector3d& start_W,
                                          const Eigen::Vector3d& goal_W,
                                          const Eigen::Vector3d& bounds_min_W,
                                          const Eigen::Vector3d& bounds_max_W,
                                          const PolynomialSteerOptions& options);

}  // namespace lander::planning::testing
