#pragma once

// RRT* whose random draws repeat: OMPL's global seed takes effect only before its first RNG
// exists, so the two places RRT* draws from (the planner's goal bias and the state sampler)
// each get their own local seed instead (see rrt_star.h)
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <cstdint>

namespace lander::planning {

class SeededSampler : public ompl::base::RealVectorStateSampler {
 public:
  SeededSampler(const ompl::base::StateSpace* space, std::uint32_t seed)
      : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRrtStar : public ompl::geometric::RRTstar {
 public:
  SeededRrtStar(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) : RRTstar(si) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace lander::planning
