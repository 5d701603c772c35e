#include "autonomy/mission/leg_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/mission/energy_model.h"

namespace lander::mission {
namespace {

TEST(LegPath, TrapezoidReachesItsCruiseSpeedAndEndsAtRest) {
  // 10 m at 0.5 m/s, 0.5 m/s^2: 1 s up, 1 s down, 0.25 m each; 9.5 m at cruise = 19 s
  const LegPath path(Eigen::Vector3d::Zero(), 2.0, {{{10.0, 0.0, 0.0}, 0.5}}, 0.5, 0.3);
  EXPECT_NEAR(path.end_time() - path.start_time(), 21.0, 1e-12);
  EXPECT_NEAR(path.Length(), 10.0, 1e-12);
  EXPECT_NEAR(path.Sample(2.0 + 1.0).p_W.x(), 0.25, 1e-12);
  EXPECT_NEAR(path.Sample(2.0 + 10.0).v_W.x(), 0.5, 1e-12);
  EXPECT_NEAR(path.Sample(2.0 + 0.5).a_W.x(), 0.5, 1e-12);
  EXPECT_NEAR(path.Sample(2.0 + 20.5).a_W.x(), -0.5, 1e-12);
  EXPECT_NEAR((path.Sample(30.0).p_W - Eigen::Vector3d(10, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(path.Sample(30.0).v_W.norm(), 0.0);
  EXPECT_EQ(path.Sample(30.0).yaw, 0.3);
  // before the start it waits at the start
  EXPECT_EQ(path.Sample(0.0).p_W, Eigen::Vector3d::Zero());
}

TEST(LegPath, ShortLegIsATriangleAndPositionIsContinuous) {
  // 0.5 m at up to 1 m/s with 1 m/s^2: the peak is sqrt(0.5) m/s
  const LegPath path(Eigen::Vector3d::Zero(), 0.0,
                     {{{0.0, 0.5, 0.0}, 1.0}, {{0.0, 0.5, 3.0}, 1.0}, {{0.0, 0.5, 3.0}, 1.0}}, 1.0,
                     0.0);
  double peak = 0.0;
  Eigen::Vector3d last = path.Sample(0.0).p_W;
  for (double t = 0.0; t < path.end_time() + 1.0; t += 0.001) {
    const msgs::TrajectorySample s = path.Sample(t);
    EXPECT_LT((s.p_W - last).norm(), 1.0 * 0.001 + 1e-9) << t;  // never faster than 1 m/s
    last = s.p_W;
    if (t < 2 * std::sqrt(0.5)) peak = std::max(peak, s.v_W.norm());
  }
  EXPECT_NEAR(peak, std::sqrt(0.5), 1e-3);
  EXPECT_EQ(path.LegAt(0.1), 0);
  EXPECT_EQ(path.LegAt(2.0), 1);
  EXPECT_EQ(path.LegAt(path.end_time() + 1.0), 3);  // the zero-length third leg is skipped
}

TEST(LawnMower, LanesCoverBothEdgesNoFartherApartThanTheSpacing) {
  const std::vector<Eigen::Vector3d> corners =
      LawnMowerCorners({-10.0, -5.0}, {10.0, 6.0}, 8.0, 4.0);
  // 11 m wide at 4 m: 4 lanes 3.67 m apart
  ASSERT_EQ(corners.size(), 8u);
  EXPECT_EQ(corners.front(), Eigen::Vector3d(-10.0, -5.0, 8.0));
  EXPECT_NEAR(corners.back().y(), 6.0, 1e-12);
  for (size_t i = 0; i + 1 < corners.size(); i += 2) {
    EXPECT_EQ(corners[i].y(), corners[i + 1].y());  // a lane runs along x
    EXPECT_EQ(std::abs(corners[i + 1].x() - corners[i].x()), 20.0);
    if (i + 2 < corners.size()) {
      EXPECT_LE(corners[i + 2].y() - corners[i].y(), 4.0);
      EXPECT_EQ(corners[i + 2].x(), corners[i + 1].x());  // the turn is at the same end
    }
    EXPECT_EQ(corners[i].z(), 8.0);
  }
  EXPECT_EQ(LawnMowerCorners({0.0, 2.0}, {5.0, 2.0}, 3.0, 1.0).size(), 2u);  // a single lane
}

TEST(EnergyModel, HoverPowerTimesFlightTimePlusClimbEnergy) {
  EnergyModelOptions o;
  o.cruise_speed = 2.0;
  o.vertical_speed = 0.5;
  o.mass = 3.0;
  o.climb_efficiency = 0.5;
  o.gravity = 10.0;
  // 6 m across at 2 m/s: 3 s at 200 W
  EXPECT_NEAR(EnergyToReach(o, 200.0, {0, 0, 5}, {6, 0, 5}), 600.0, 1e-9);
  // 2 m down at 0.5 m/s: 4 s, nothing back
  EXPECT_NEAR(EnergyToReach(o, 200.0, {0, 0, 5}, {0, 0, 3}), 800.0, 1e-9);
  // 2 m up: 4 s, plus m g h / eta = 3 * 10 * 2 / 0.5
  EXPECT_NEAR(EnergyToReach(o, 200.0, {0, 0, 3}, {0, 0, 5}), 800.0 + 120.0, 1e-9);
}

}  // namespace
}  // namespace lander::mission
