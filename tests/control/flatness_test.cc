#include "autonomy/control/flatness.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lander::control {
namespace {

constexpr double kMass = 2.4, kG = 9.81, kDeg = M_PI / 180.0;

TEST(Flatness, NoAccelerationIsLevelAtTheWeightWithTheGivenYaw) {
  const AttitudeThrust a = AccelerationToAttitude(Eigen::Vector3d::Zero(), 0.7, kMass, kG, 0.4);
  EXPECT_NEAR(a.tilt, 0.0, 1e-12);
  EXPECT_NEAR(a.force_W.norm(), kMass * kG, 1e-12);
  EXPECT_TRUE(a.q_W_B.isApprox(Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ())),
                               1e-12));
}

TEST(Flatness, HorizontalAccelerationTiltsTowardItByAtanOfAOverG) {
  // east at g tan(10 deg), heading north: the vehicle rolls right (z_B leans east)
  const Eigen::Vector3d a_W(kG * std::tan(10 * kDeg), 0.0, 0.0);
  const AttitudeThrust a = AccelerationToAttitude(a_W, M_PI / 2, kMass, kG, 0.4);
  EXPECT_NEAR(a.tilt, 10 * kDeg, 1e-12);
  EXPECT_NEAR(a.force_W.norm(), kMass * kG / std::cos(10 * kDeg), 1e-9);
  const Eigen::Vector3d z_B = a.q_W_B * Eigen::Vector3d::UnitZ();
  EXPECT_GT(z_B.x(), 0.0);
  EXPECT_NEAR(z_B.y(), 0.0, 1e-12);
  EXPECT_NEAR(Yaw(a.q_W_B), M_PI / 2, 1e-12);
  EXPECT_NEAR(Tilt(a.q_W_B), 10 * kDeg, 1e-12);
}

TEST(Flatness, TiltBeyondTheLimitIsClampedKeepingTheLift) {
  const double max_tilt = 20 * kDeg;
  const Eigen::Vector3d a_W(-8.0, 6.0, 1.0);  // atan(10 / 10.81) = 42.8 deg wanted
  const AttitudeThrust a = AccelerationToAttitude(a_W, 0.0, kMass, kG, max_tilt);
  EXPECT_NEAR(a.tilt, max_tilt, 1e-12);
  EXPECT_NEAR(a.force_W.z(), kMass * (kG + 1.0), 1e-12);
  // the horizontal direction is kept
  EXPECT_NEAR(std::atan2(a.force_W.y(), a.force_W.x()), std::atan2(6.0, -8.0), 1e-12);
}

TEST(Flatness, FreeFallDemandKeepsAMinimumLiftSoTheDirectionIsDefined) {
  const AttitudeThrust a =
      AccelerationToAttitude(Eigen::Vector3d(1.0, 0.0, -kG), 0.0, kMass, kG, 0.4);
  EXPECT_NEAR(a.force_W.z(), 0.1 * kMass * kG, 1e-12);
  EXPECT_LE(a.tilt, 0.4 + 1e-12);
}

}  // namespace
}  // namespace lander::control
