#include "autonomy/planning/polynomial_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/planning/minimum_snap.h"

namespace lander::planning {
namespace {

PolynomialTrajectory Through(std::vector<Eigen::Vector3d> waypoints, std::vector<double> times,
                             double start_time) {
  MinimumSnapProblem problem;
  problem.waypoints_W = std::move(waypoints);
  return PolynomialTrajectory(SolveMinimumSnap(problem, times).segments, start_time);
}

TEST(PolynomialTrajectory, SamplesInSimTimeAndClampsAtTheEnds) {
  const PolynomialTrajectory trajectory = Through({{0, 0, 1}, {4, 0, 1}, {4, 4, 1}}, {2, 3}, 10.0);
  EXPECT_DOUBLE_EQ(trajectory.start_time(), 10.0);
  EXPECT_DOUBLE_EQ(trajectory.end_time(), 15.0);
  EXPECT_DOUBLE_EQ(trajectory.SegmentStart(1), 12.0);
  EXPECT_LT((trajectory.Sample(12.0).p_W - Eigen::Vector3d(4, 0, 1)).norm(), 1e-9);
  const msgs::TrajectorySample after = trajectory.Sample(99.0);
  EXPECT_DOUBLE_EQ(after.t, 99.0);
  EXPECT_LT((after.p_W - Eigen::Vector3d(4, 4, 1)).norm(), 1e-9);
  EXPECT_LT(after.v_W.norm() + after.a_W.norm() + after.j_W.norm(), 1e-9);
  EXPECT_LT((trajectory.Sample(0.0).p_W - Eigen::Vector3d(0, 0, 1)).norm(), 1e-9);
  // the sample's derivatives are those of the position
  const double t = 13.3, h = 1e-5;
  const msgs::TrajectorySample s = trajectory.Sample(t);
  EXPECT_LT(
      (s.v_W - (trajectory.Sample(t + h).p_W - trajectory.Sample(t - h).p_W) / (2 * h)).norm(),
      1e-6);
  EXPECT_LT(
      (s.j_W - (trajectory.Sample(t + h).a_W - trajectory.Sample(t - h).a_W) / (2 * h)).norm(),
      1e-4);
}

TEST(PolynomialTrajectory, YawFacesTheTravelDirectionWithinTheRateLimit) {
  PolynomialTrajectory trajectory = Through({{0, 0, 1}, {0, 10, 1}}, {8}, 0.0);  // due north
  YawOptions options;
  options.constant_yaw = 0.0;  // facing east at the start
  trajectory.ComputeYaw(options);
  EXPECT_NEAR(trajectory.Yaw(0.0), 0.0, 1e-12);
  EXPECT_NEAR(trajectory.Yaw(5.0), M_PI / 2, 1e-6);
  double previous = trajectory.Yaw(0.0);
  for (double t = 0.01; t <= 8.0; t += 0.01) {
    const double yaw = trajectory.Yaw(t);
    EXPECT_LE(std::abs(std::remainder(yaw - previous, 2 * M_PI)),
              options.max_yaw_rate * 0.01 + 1e-9);
    previous = yaw;
  }
}

TEST(PolynomialTrajectory, YawHoldsWhenVerticalOrConstant) {
  PolynomialTrajectory vertical = Through({{0, 0, 5}, {0, 0, 1}}, {6}, 0.0);
  YawOptions options;
  options.constant_yaw = 2.0;
  vertical.ComputeYaw(options);
  for (double t = 0.0; t <= 6.0; t += 0.5) EXPECT_NEAR(vertical.Yaw(t), 2.0, 1e-12);

  PolynomialTrajectory west = Through({{0, 0, 1}, {-10, 0, 1}}, {8}, 0.0);
  options.mode = YawMode::kConstant;
  options.constant_yaw = -1.0;
  west.ComputeYaw(options);
  for (double t = 0.0; t <= 8.0; t += 0.5) EXPECT_NEAR(west.Yaw(t), -1.0, 1e-12);

  // travelling west the heading is pi, never a wrap-around jump through zero
  options.mode = YawMode::kFaceTravel;
  options.constant_yaw = 3.0;
  west.ComputeYaw(options);
  EXPECT_NEAR(std::abs(west.Yaw(4.0)), M_PI, 1e-6);
}

}  // namespace
}  // namespace lander::planning
