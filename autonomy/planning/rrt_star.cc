#include "autonomy/planning/rrt_star.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "autonomy/planning/seeded_rrt_star.h"
#include "core/validation.h"

namespace lander::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Eigen::Vector3d ToVector(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1], s->values[2]};
}

// one definition of a valid straight motion for the search and the line-of-sight pruning
class CheckerMotionValidator : public ob::MotionValidator {
 public:
  CheckerMotionValidator(const ob::SpaceInformationPtr& si, const CollisionChecker& checker)
      : MotionValidator(si), checker_(checker) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool valid = checker_.IsMotionValid(ToVector(s1), ToVector(s2));
    valid ? ++valid_ : ++invalid_;
    return valid;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const Eigen::Vector3d a = ToVector(s1), b = ToVector(s2);
    const double resolution = checker_.options().motion_resolution;
    const int steps = std::max(1, int(std::ceil((b - a).norm() / resolution)));
    for (int i = 1; i <= steps; ++i) {
      if (!checker_.IsStateValid(a + (b - a) * (double(i) / steps))) {
        last_valid.second = double(i - 1) / steps;
        if (last_valid.first != nullptr) {
          si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
        }
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

 private:
  const CollisionChecker& checker_;
};

bool InBox(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

}  // namespace

std::string RrtStarOptions::Validate() const {
  if (!IsPositive(time_limit)) return FieldError("time_limit", time_limit, "must be > 0");
  if (max_iterations < 1) return FieldError("max_iterations", max_iterations, "must be >= 1");
  if (!IsNonNegative(cost_threshold_factor) ||
      (cost_threshold_factor > 0.0 && cost_threshold_factor < 1.0)) {
    return FieldError("cost_threshold_factor", cost_threshold_factor, "must be 0 or >= 1");
  }
  if (!IsPositive(range)) return FieldError("range", range, "must be > 0");
  if (!(goal_bias >= 0.0 && goal_bias <= 1.0)) {
    return FieldError("goal_bias", goal_bias, "must be in [0, 1]");
  }
  if (!IsPositive(rewire_factor)) return FieldError("rewire_factor", rewire_factor, "must be > 0");
  if (seed == 0) return FieldError("seed", seed, "must be > 0");
  return "";
}

const char* ToString(RrtStarStatus status) {
  switch (status) {
    case RrtStarStatus::kSuccess:
      return "success";
    case RrtStarStatus::kStartInvalid:
      return "start invalid";
    case RrtStarStatus::kGoalInvalid:
      return "goal invalid";
    case RrtStarStatus::kTimeout:
      return "timeout";
    case RrtStarStatus::kIterationLimit:
      return "iteration limit";
    case RrtStarStatus::kInvalidOptions:
      return "invalid options";
  }
  return "unknown";
}

RrtStarResult PlanRrtStar(const CollisionChecker& checker, const Eigen::Vector3d& start_W,
                          const Eigen::Vector3d& goal_W, const Eigen::Vector3d& bounds_min_W,
                          const Eigen::Vector3d& bounds_max_W, const RrtStarOptions& options) {
  RrtStarResult result;
  if (const std::string error = options.Validate(); !error.empty()) {
    result.message = "rrt options: " + error;
    return result;
  }
  auto describe = [](const Eigen::Vector3d& p) {
    std::ostringstream out;
    out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
    return out.str();
  };
  if (!InBox(start_W, bounds_min_W, bounds_max_W) || !checker.IsStateValid(start_W)) {
    result.status = RrtStarStatus::kStartInvalid;
    result.message = "start " + describe(start_W) + " is outside the bounds or within " +
                     std::to_string(checker.options().ClearanceRadius()) + " m of an obstacle";
    return result;
  }
  if (!InBox(goal_W, bounds_min_W, bounds_max_W) || !checker.IsStateValid(goal_W)) {
    result.status = RrtStarStatus::kGoalInvalid;
    result.message = "goal " + describe(goal_W) +
                     " is outside the bounds, within the clearance radius of an obstacle, or "
                     "near unknown space";
    return result;
  }

  // OMPL prints an INFO line per solve; a Monte Carlo run would drown in them
  if (ompl::msg::getLogLevel() < ompl::msg::LOG_WARN) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, bounds_min_W[i]);
    bounds.setHigh(i, bounds_max_W[i]);
  }
  space->setBounds(bounds);
  // a different stream from the planner's: the same seed in both would correlate the draws
  const std::uint32_t sampler_seed = options.seed * 2654435761u + 1u;
  space->setStateSamplerAllocator([sampler_seed](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, sampler_seed);
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&checker](const ob::State* s) { return checker.IsStateValid(ToVector(s)); });
  si->setMotionValidator(std::make_shared<CheckerMotionValidator>(si, checker));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int i = 0; i < 3; ++i) {
    start[i] = start_W[i];
    goal[i] = goal_W[i];
  }
  pdef->setStartAndGoalStates(start, goal);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  const double straight = (goal_W - start_W).norm();
  objective->setCostThreshold(options.cost_threshold_factor > 0.0
                                  ? ob::Cost(options.cost_threshold_factor * straight)
                                  : objective->infiniteCost());
  pdef->setOptimizationObjective(objective);

  auto planner = std::make_shared<SeededRrtStar>(si, options.seed);
  planner->setRange(options.range);
  planner->setGoalBias(options.goal_bias);
  planner->setRewireFactor(options.rewire_factor);
  planner->setProblemDefinition(pdef);
  planner->setup();

  using Clock = std::chrono::steady_clock;
  const Clock::time_point begin = Clock::now();
  const Clock::time_point deadline = begin + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(options.time_limit));
  int calls = 0;
  bool by_time = false;
  const ob::PlannerTerminationCondition ptc([&] {
    if (++calls > options.max_iterations) return true;
    by_time = Clock::now() > deadline;
    return by_time;
  });
  planner->solve(ptc);
  result.time = std::chrono::duration<double>(Clock::now() - begin).count();
  result.iterations = int(planner->numIterations());
  result.ended_by_time = by_time;

  if (!pdef->hasExactSolution()) {
    result.status = by_time ? RrtStarStatus::kTimeout : RrtStarStatus::kIterationLimit;
    std::ostringstream out;
    // no wall time in the message: it goes into the mission's log, which the same seed must
    // reproduce byte for byte (result.time keeps it)
    out << "no path from " << describe(start_W) << " to " << describe(goal_W) << " after "
        << result.iterations << " iterations (" << (by_time ? "time_limit" : "max_iterations")
        << " reached)";
    result.message = out.str();
    return result;
  }
  auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  for (const ob::State* s : path.getStates()) result.path_W.push_back(ToVector(s));
  result.cost = path.length();
  result.status = RrtStarStatus::kSuccess;
  std::ostringstream out;
  out << "path of " << result.path_W.size() << " states, " << result.cost << " m, after "
      << result.iterations << " iterations";
  result.message = out.str();
  return result;
}

}  // namespace lander::planning
