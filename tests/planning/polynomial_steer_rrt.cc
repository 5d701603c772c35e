#include "tests/planning/polynomial_steer_rrt.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <chrono>
#include <cmath>

#include "autonomy/planning/minimum_snap.h"
#include "autonomy/planning/seeded_rrt_star.h"

namespace lander::planning::testing {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

struct Edge {
  bool ok = false;
  PolynomialSegment segment;
  double cost = 0.0;
};

Edge Steer(const ob::State* from, const ob::State* to, double time_penalty) {
  const auto* a = from->as<ob::RealVectorStateSpace::StateType>();
  const auto* b = to->as<ob::RealVectorStateSpace::StateType>();
  MinimumSnapProblem problem;
  problem.waypoints_W = {{a->values[0], a->values[1], a->values[2]},
                         {b->values[0], b->values[1], b->values[2]}};
  problem.start.velocity = {a->values[3], a->values[4], a->values[5]};
  problem.end.velocity = {b->values[3], b->values[4], b->values[5]};
  const double length = (problem.waypoints_W[1] - problem.waypoints_W[0]).norm();
  const double t =
      std::max(0.2, std::pow(7.0 * 100800.0 * length * length / time_penalty, 1.0 / 8.0));
  const MinimumSnapSolution solution = SolveMinimumSnap(problem, {t});
  Edge edge;
  if (!solution.ok) return edge;
  edge.ok = true;
  edge.segment = solution.segments[0];
  edge.cost = solution.snap_cost + time_penalty * t;
  return edge;
}

class EdgeCost : public ob::OptimizationObjective {
 public:
  EdgeCost(const ob::SpaceInformationPtr& si, double time_penalty)
      : OptimizationObjective(si), time_penalty_(time_penalty) {}
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const Edge edge = Steer(s1, s2, time_penalty_);
    return edge.ok ? ob::Cost(edge.cost) : infiniteCost();
  }

 private:
  double time_penalty_;
};

class EdgeValidator : public ob::MotionValidator {
 public:
  EdgeValidator(const ob::SpaceInformationPtr& si, const CollisionChecker& checker,
                const PolynomialSteerOptions& options)
      : MotionValidator(si), checker_(checker), options_(options) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Edge edge = Steer(s1, s2, options_.time_penalty);
    if (!edge.ok) return false;
    const double dt = 0.02;
    const double step = checker_.options().motion_resolution;
    double arc = step;
    Eigen::Vector3d previous = edge.segment.Evaluate(0.0, 0);
    for (double t = 0.0; t <= edge.segment.duration + 1e-9; t += dt) {
      const Eigen::Vector3d p = edge.segment.Evaluate(t, 0);
      if (edge.segment.Evaluate(t, 1).norm() > options_.max_speed ||
          edge.segment.Evaluate(t, 2).norm() > options_.max_acceleration) {
        return false;
      }
      arc += (p - previous).norm();
      previous = p;
      if (arc >= step) {
        if (!checker_.IsStateValid(p)) return false;
        arc = 0.0;
      }
    }
    return checker_.IsStateValid(edge.segment.Evaluate(edge.segment.duration, 0));
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const bool valid = checkMotion(s1, s2);
    if (!valid) last_valid.second = 0.0;
    if (!valid && last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
    return valid;
  }

 private:
  const CollisionChecker& checker_;
  PolynomialSteerOptions options_;
};

// the state at p_W with no velocity: the search runs rest to rest, like the landing approach
ob::ScopedState<ob::RealVectorStateSpace> AtRest(const ob::StateSpacePtr& space,
                                                 const Eigen::Vector3d& p_W) {
  ob::ScopedState<ob::RealVectorStateSpace> state(space);
  for (int i = 0; i < 3; ++i) {
    state[i] = p_W[i];
    state[3 + i] = 0.0;
  }
  return state;
}

}  // namespace

PolynomialSteerResult PlanPolynomialSteer(const CollisionChecker& checker,
                                          const Eigen::Vector3d& start_W,
                                          const Eigen::Vector3d& goal_W,
                                          const Eigen::Vector3d& bounds_min_W,
                                          const Eigen::Vector3d& bounds_max_W,
                                          const PolynomialSteerOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  auto space = std::make_shared<ob::RealVectorStateSpace>(6);
  ob::RealVectorBounds bounds(6);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, bounds_min_W[i]);
    bounds.setHigh(i, bounds_max_W[i]);
    bounds.setLow(3 + i, -options.max_speed);
    bounds.setHigh(3 + i, options.max_speed);
  }
  space->setBounds(bounds);
  const std::uint32_t seed = options.rrt.seed * 2654435761u + 1u;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&checker, &options](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return Eigen::Vector3d(v->values[3], v->values[4], v->values[5]).norm() <= options.max_speed &&
           checker.IsStateValid({v->values[0], v->values[1], v->values[2]});
  });
  si->setMotionValidator(std::make_shared<EdgeValidator>(si, checker, options));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(AtRest(space, start_W), AtRest(space, goal_W));
  pdef->setOptimizationObjective(std::make_shared<EdgeCost>(si, options.time_penalty));

  auto planner = std::make_shared<SeededRrtStar>(si, options.rrt.seed);
  planner->setRange(options.rrt.range * 1.5);  // in R^6 the velocity part takes a share
  planner->setGoalBias(options.rrt.goal_bias);
  planner->setRewireFactor(options.rrt.rewire_factor);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const auto deadline = begin + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(options.rrt.time_limit));
  int calls = 0;
  planner->solve(ob::PlannerTerminationCondition([&] {
    return ++calls > options.rrt.max_iterations || std::chrono::steady_clock::now() > deadline;
  }));

  PolynomialSteerResult result;
  result.iterations = int(planner->numIterations());
  result.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (!pdef->hasExactSolution()) return result;
  result.solved = true;
  const auto& states = pdef->getSolutionPath()->as<og::PathGeometric>()->getStates();
  for (size_t i = 1; i < states.size(); ++i) {
    const Edge edge = Steer(states[i - 1], states[i], options.time_penalty);
    result.cost += edge.cost;
    result.duration += edge.segment.duration;
    Eigen::Vector3d previous = edge.segment.Evaluate(0.0, 0);
    for (double t = 0.01; t <= edge.segment.duration + 1e-9; t += 0.01) {
      const Eigen::Vector3d p = edge.segment.Evaluate(std::min(t, edge.segment.duration), 0);
      result.length += (p - previous).norm();
      previous = p;
    }
    ++result.edges;
  }
  return result;
}

}  // namespace lander::planning::testing
