#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "autonomy/planning/collision_checker.h"

namespace lander::planning {

// OMPL's RRT* (Karaman and Frazzoli 2011) in R^3, the path search of the paper's section III-D.
//
// determinism: every random number the search draws comes from two OMPL RNG instances (the
// planner's goal-bias draw and the uniform state sampler), and both are given `seed` through
// RNG::setLocalSeed. the process-global ompl::RNG::setSeed is not used: it only takes effect
// before OMPL's first RNG exists, so a second plan in the same process (or a planner running on
// another thread) would not repeat. the nearest-neighbour structure's own randomness changes its
// shape, never its (exact) answers. so the same seed, options and map give the same path whenever
// the search ends by max_iterations or the cost threshold; a search cut short by time_limit
// depends on the machine's speed and is reported as such (RrtStarResult::ended_by_time).
struct RrtStarOptions {
  double time_limit = 1.0;  // s, wall clock; the safety net, not the reproducible bound
  // planner iterations: the reproducible bound. the line-of-sight pruning straightens what the
  // search leaves, so a few hundred suffice (Planning/LandingPathIterations: 250 to 4000
  // iterations give the same approach within 10 %)
  int max_iterations = 500;
  // stop as soon as the path is no longer than this factor times the straight-line distance
  // (ompl::base::OptimizationObjective::setCostThreshold); 0 disables the early stop
  double cost_threshold_factor = 1.05;
  double range = 3.0;          // m, longest extension of the tree per iteration
  double goal_bias = 0.05;     // probability of sampling the goal
  double rewire_factor = 1.1;  // scales the RRT* connection radius (>= 1 keeps optimality)
  std::uint32_t seed = 1;      // seeds both OMPL RNG instances the search uses; > 0

  std::string Validate() const;
};

enum class RrtStarStatus {
  kSuccess,         // exact path from start to goal
  kStartInvalid,    // the start collides (or lies outside the bounds)
  kGoalInvalid,     // the goal collides (or lies outside the bounds)
  kTimeout,         // time_limit ran out before any path reached the goal
  kIterationLimit,  // max_iterations ran out before any path reached the goal
  kInvalidOptions,
};
const char* ToString(RrtStarStatus status);

struct RrtStarResult {
  RrtStarStatus status = RrtStarStatus::kInvalidOptions;
  std::string message;
  std::vector<Eigen::Vector3d> path_W;  // start, ..., goal when kSuccess
  double cost = 0.0;                    // m, path length
  int iterations = 0;
  double time = 0.0;           // s, wall clock spent searching (reported only)
  bool ended_by_time = false;  // the time limit, not iterations or cost, stopped the search
};

// searches within the box [bounds_min_W, bounds_max_W], which must lie inside the checker's grid
RrtStarResult PlanRrtStar(const CollisionChecker& checker, const Eigen::Vector3d& start_W,
                          const Eigen::Vector3d& goal_W, const Eigen::Vector3d& bounds_min_W,
                          const Eigen::Vector3d& bounds_max_W, const RrtStarOptions& options);

}  // namespace lander::planning
