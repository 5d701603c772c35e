#include "autonomy/planning/minimum_snap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/planning/time_allocation.h"

namespace lander::planning {
namespace {

MinimumSnapProblem ZigZag() {
  MinimumSnapProblem problem;
  problem.waypoints_W = {{0, 0, 2}, {4, 1, 3}, {6, 5, 3}, {3, 8, 5}, {9, 9, 2}};
  problem.start.velocity = Eigen::Vector3d(0.5, -0.2, 0.1);
  return problem;
}

std::vector<double> Times() { return {2.0, 1.5, 2.5, 3.0}; }

TEST(MinimumSnap, PassesThroughEveryWaypointWithinAMillimetre) {
  const MinimumSnapProblem problem = ZigZag();
  const MinimumSnapSolution solution = SolveMinimumSnap(problem, Times());
  ASSERT_TRUE(solution.ok) << solution.message;
  ASSERT_EQ(solution.segments.size(), 4u);
  for (size_t s = 0; s < solution.segments.size(); ++s) {
    const PolynomialSegment& segment = solution.segments[s];
    EXPECT_LT((segment.Evaluate(0.0, 0) - problem.waypoints_W[s]).norm(), 1e-3);
    EXPECT_LT((segment.Evaluate(segment.duration, 0) - problem.waypoints_W[s + 1]).norm(), 1e-3);
  }
}

TEST(MinimumSnap, IsContinuousUpToSnapAtEveryJoint) {
  const MinimumSnapSolution solution = SolveMinimumSnap(ZigZag(), Times());
  ASSERT_TRUE(solution.ok);
  for (size_t s = 0; s + 1 < solution.segments.size(); ++s) {
    const PolynomialSegment& left = solution.segments[s];
    const PolynomialSegment& right = solution.segments[s + 1];
    for (int order = 0; order <= 4; ++order) {
      const Eigen::Vector3d l = left.Evaluate(left.duration, order);
      const Eigen::Vector3d r = right.Evaluate(0.0, order);
      // relative to the derivative's size: snap is fixed only by the optimality conditions
      EXPECT_LT((l - r).norm(), 1e-6 * (1.0 + l.norm()))
          << "joint " << s << " order " << order << ": " << l.transpose() << " vs "
          << r.transpose();
    }
  }
}

TEST(MinimumSnap, MeetsTheEndpointDerivatives) {
  MinimumSnapProblem problem = ZigZag();
  problem.end.velocity = Eigen::Vector3d(0, 0, -0.5);
  problem.end.acceleration = Eigen::Vector3d(0.1, 0, 0);
  const MinimumSnapSolution solution = SolveMinimumSnap(problem, Times());
  ASSERT_TRUE(solution.ok);
  const PolynomialSegment& first = solution.segments.front();
  const PolynomialSegment& last = solution.segments.back();
  EXPECT_LT((first.Evaluate(0, 1) - problem.start.velocity).norm(), 1e-9);
  EXPECT_LT(first.Evaluate(0, 2).norm(), 1e-9);
  EXPECT_LT(first.Evaluate(0, 3).norm(), 1e-9);
  EXPECT_LT((last.Evaluate(last.duration, 1) - problem.end.velocity).norm(), 1e-9);
  EXPECT_LT((last.Evaluate(last.duration, 2) - problem.end.acceleration).norm(), 1e-9);
  EXPECT_LT(last.Evaluate(last.duration, 3).norm(), 1e-9);
}

// a rest-to-rest piece of length L and time T is L (35 s^4 - 84 s^5 + 70 s^6 - 20 s^7) with
// s = t / T, whose snap integral is 100800 L^2 / T^7
TEST(MinimumSnap, RestToRestPieceIsTheKnownPolynomial) {
  MinimumSnapProblem problem;
  problem.waypoints_W = {{1, 2, 3}, {4, 6, 3}};  // L = 5
  const double T = 2.0;
  const MinimumSnapSolution solution = SolveMinimumSnap(problem, {T});
  ASSERT_TRUE(solution.ok);
  for (double s : {0.1, 0.37, 0.5, 0.9}) {
    const double shape =
        35 * std::pow(s, 4) - 84 * std::pow(s, 5) + 70 * std::pow(s, 6) - 20 * std::pow(s, 7);
    const Eigen::Vector3d expected =
        problem.waypoints_W[0] + shape * (problem.waypoints_W[1] - problem.waypoints_W[0]);
    EXPECT_LT((solution.segments[0].Evaluate(s * T, 0) - expected).norm(), 1e-9);
  }
  EXPECT_NEAR(solution.snap_cost, 100800.0 * 25.0 / std::pow(T, 7), 1e-6 * solution.snap_cost);
}

TEST(MinimumSnap, CostIsTheIntegralOfSquaredSnap) {
  const MinimumSnapSolution solution = SolveMinimumSnap(ZigZag(), Times());
  ASSERT_TRUE(solution.ok);
  double integral = 0.0;
  for (const PolynomialSegment& segment : solution.segments) {
    const int n = 4000;  // midpoint rule
    for (int k = 0; k < n; ++k) {
      integral += segment.Evaluate((k + 0.5) * segment.duration / n, 4).squaredNorm() *
                  segment.duration / n;
    }
  }
  EXPECT_NEAR(solution.snap_cost, integral, 1e-4 * integral);
}

// vertical-only waypoints (a climb, a pause point, the descent) stay on the vertical line
TEST(MinimumSnap, VerticalOnlyWaypointsStayVertical) {
  MinimumSnapProblem problem;
  problem.waypoints_W = {{2, 3, 10}, {2, 3, 7}, {2, 3, 4}, {2, 3, 2}};
  const TimeAllocationResult times = OptimiseSegmentTimes(problem, TimeAllocationOptions{});
  ASSERT_TRUE(times.ok) << times.message;
  const MinimumSnapSolution solution = SolveMinimumSnap(problem, times.times);
  ASSERT_TRUE(solution.ok) << solution.message;
  for (const PolynomialSegment& segment : solution.segments) {
    for (double f = 0.0; f <= 1.0; f += 0.05) {
      const Eigen::Vector3d p = segment.Evaluate(f * segment.duration, 0);
      EXPECT_NEAR(p.x(), 2.0, 1e-9);
      EXPECT_NEAR(p.y(), 3.0, 1e-9);
      EXPECT_LT(segment.Evaluate(f * segment.duration, 1).head<2>().norm(), 1e-9);
    }
  }
  EXPECT_NEAR(solution.segments.back().Evaluate(solution.segments.back().duration, 0).z(), 2.0,
              1e-9);
}

TEST(MinimumSnap, CollinearWaypointsStayOnTheLine) {
  const Eigen::Vector3d a(1, -2, 3), direction = Eigen::Vector3d(3, 4, 1).normalized();
  MinimumSnapProblem problem;
  for (double s : {0.0, 2.0, 2.5, 7.0, 12.0}) problem.waypoints_W.push_back(a + s * direction);
  const TimeAllocationResult times = OptimiseSegmentTimes(problem, TimeAllocationOptions{});
  ASSERT_TRUE(times.ok) << times.message;
  const MinimumSnapSolution solution = SolveMinimumSnap(problem, times.times);
  ASSERT_TRUE(solution.ok);
  for (const PolynomialSegment& segment : solution.segments) {
    for (double f = 0.0; f <= 1.0; f += 0.02) {
      const Eigen::Vector3d p = segment.Evaluate(f * segment.duration, 0) - a;
      EXPECT_LT((p - p.dot(direction) * direction).norm(), 1e-9);
    }
  }
}

TEST(MinimumSnap, BadInputsGiveAMessage) {
  MinimumSnapProblem one;
  one.waypoints_W = {{0, 0, 0}};
  EXPECT_FALSE(SolveMinimumSnap(one, {}).ok);
  EXPECT_NE(SolveMinimumSnap(one, {}).message.find("waypoints_W"), std::string::npos);
  const MinimumSnapProblem problem = ZigZag();
  EXPECT_NE(SolveMinimumSnap(problem, {1.0}).message.find("segment_times"), std::string::npos);
  EXPECT_FALSE(SolveMinimumSnap(problem, {1.0, 0.0, 1.0, 1.0}).ok);
  MinimumSnapProblem nan = ZigZag();
  nan.waypoints_W[2].x() = std::nan("");
  EXPECT_NE(SolveMinimumSnap(nan, Times()).message.find("waypoints_W[2]"), std::string::npos);
}

}  // namespace
}  // namespace lander::planning
