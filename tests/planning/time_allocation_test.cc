#include "autonomy/planning/time_allocation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/planning/feasibility.h"

namespace lander::planning {
namespace {

MinimumSnapProblem Corner() {
  MinimumSnapProblem problem;
  problem.waypoints_W = {{0, 0, 3}, {12, 0, 3}, {12, 2, 4}, {20, 9, 6}, {21, 9, 4}};
  return problem;
}

TEST(TimeAllocation, OptimisedTimesCostLessThanTheInitialGuess) {
  const TimeAllocationOptions options;
  const TimeAllocationResult result = OptimiseSegmentTimes(Corner(), options);
  ASSERT_TRUE(result.ok) << result.message;
  EXPECT_LT(result.cost, result.initial_cost);
  EXPECT_NEAR(result.cost, TimeAllocationCost(Corner(), result.times, options.time_penalty),
              1e-9 * result.cost);
  EXPECT_NEAR(result.initial_cost,
              TimeAllocationCost(Corner(), result.initial_times, options.time_penalty),
              1e-9 * result.initial_cost);
  for (double t : result.times) {
    EXPECT_GE(t, options.min_segment_time);
    EXPECT_LE(t, options.max_segment_time);
  }
}

// one rest-to-rest piece: J(T) = 100800 L^2 / T^7 + k T is least at T = (7 * 100800 L^2 / k)^(1/8)
TEST(TimeAllocation, SinglePieceFindsTheAnalyticOptimum) {
  MinimumSnapProblem problem;
  problem.waypoints_W = {{0, 0, 0}, {6, 8, 0}};  // L = 10
  TimeAllocationOptions options;
  options.time_penalty = 20.0;
  const TimeAllocationResult result = OptimiseSegmentTimes(problem, options);
  ASSERT_TRUE(result.ok);
  const double expected = std::pow(7.0 * 100800.0 * 100.0 / options.time_penalty, 1.0 / 8.0);
  EXPECT_NEAR(result.times[0], expected, 1e-2 * expected);
}

TEST(TimeAllocation, InitialGuessGrowsWithLength) {
  MinimumSnapProblem problem;
  problem.waypoints_W = {{0, 0, 0}, {0.2, 0, 0}, {10.2, 0, 0}, {40.2, 0, 0}};
  const std::vector<double> t = InitialSegmentTimes(problem, TimeAllocationOptions{});
  ASSERT_EQ(t.size(), 3u);
  EXPECT_LT(t[0], t[1]);
  EXPECT_LT(t[1], t[2]);
}

// an aggressive time penalty gives a trajectory far beyond the limits; after the stretch every
// limit holds on an independent, finer sampling
TEST(Feasibility, LimitsHoldAfterStretching) {
  TimeAllocationOptions aggressive;
  aggressive.time_penalty = 1e5;
  const MinimumSnapProblem problem = Corner();
  const TimeAllocationResult times = OptimiseSegmentTimes(problem, aggressive);
  ASSERT_TRUE(times.ok);
  FeasibilityOptions limits;
  limits.max_speed = 3.0;
  limits.max_acceleration = 2.5;
  limits.max_tilt = 0.3;
  const MinimumSnapSolution raw = SolveMinimumSnap(problem, times.times);
  ASSERT_FALSE(CheckFeasibility(PolynomialTrajectory(raw.segments, 0.0), limits).feasible);

  const StretchResult stretch = StretchUntilFeasible(problem, times.times, 0.0, limits);
  ASSERT_TRUE(stretch.ok) << stretch.message;
  EXPECT_GT(stretch.factor, 1.0);
  for (size_t i = 0; i < stretch.times.size(); ++i) {
    EXPECT_NEAR(stretch.times[i] / times.times[i], stretch.factor, 1e-9);  // uniform
  }
  const PolynomialTrajectory trajectory(stretch.solution.segments, 0.0);
  for (double t = 0.0; t <= trajectory.Duration(); t += 0.001) {
    const Eigen::Vector3d v = trajectory.Evaluate(t, 1), a = trajectory.Evaluate(t, 2);
    const Eigen::Vector3d f = limits.mass * (a + Eigen::Vector3d(0, 0, kGravity));
    EXPECT_LE(v.norm(), limits.max_speed * 1.001) << t;
    EXPECT_LE(a.norm(), limits.max_acceleration * 1.001) << t;
    EXPECT_LE(f.norm(), limits.thrust_fraction * limits.max_thrust * 1.001) << t;
    EXPECT_GE(f.norm(), limits.min_thrust * 0.999) << t;
    EXPECT_LE(std::acos(f.z() / f.norm()), limits.max_tilt * 1.001) << t;
  }
}

TEST(Feasibility, ReportsTheBrokenLimitByName) {
  MinimumSnapProblem problem;
  problem.waypoints_W = {{0, 0, 0}, {10, 0, 0}};
  const MinimumSnapSolution fast = SolveMinimumSnap(problem, {1.0});  // peak ~22 m/s
  const PolynomialTrajectory trajectory(fast.segments, 0.0);
  FeasibilityOptions limits;
  const FeasibilityReport report = CheckFeasibility(trajectory, limits);
  EXPECT_FALSE(report.feasible);
  // the acceleration breaks its limit first in time
  EXPECT_EQ(report.violation.rfind("max_acceleration", 0), 0u) << report.violation;
  EXPECT_NEAR(report.peak_speed, 35.0 / 16.0 * 10.0, 1e-3);

  limits.max_acceleration = 1e3;  // only the speed left to break
  limits.max_thrust = 1e5;
  limits.max_tilt = 1.5;
  const FeasibilityReport speed = CheckFeasibility(trajectory, limits);
  EXPECT_EQ(speed.violation.rfind("max_speed", 0), 0u) << speed.violation;
}

TEST(Feasibility, GivesUpWithAMessage) {
  FeasibilityOptions few;
  few.max_stretch_steps = 0;
  few.stretch_step = 1.01;
  few.max_tilt = 1e-3;  // hardly any horizontal acceleration allowed
  MinimumSnapProblem problem;
  problem.waypoints_W = {{0, 0, 0}, {10, 0, 0}};
  const StretchResult result = StretchUntilFeasible(problem, {1.0}, 0.0, few);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.message.find("infeasible"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace lander::planning
