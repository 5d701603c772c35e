#include "sim/mixer.h"

#include <gtest/gtest.h>

namespace lander::sim {
namespace {

TEST(Mixer, UnsaturatedDemandIsDeliveredExactly) {
  const VehicleOptions vehicle;
  const Mixer mixer(vehicle);
  const Eigen::Vector3d torque(0.3, -0.2, 0.05);
  const MixResult mix = mixer.Mix(25.0, torque);
  const Eigen::Vector4d wrench = mixer.Wrench(mix.thrusts);
  EXPECT_NEAR(wrench[0], 25.0, 1e-12);
  EXPECT_NEAR((wrench.tail<3>() - torque).norm(), 0.0, 1e-12);
  EXPECT_EQ(mix.roll_pitch_scale, 1.0);
  EXPECT_EQ(mix.yaw_scale, 1.0);
}

TEST(Mixer, SameSpinRotorsAreOnTheDiagonals) {
  // a pure yaw torque raises one diagonal pair and lowers the other, without roll or pitch
  const Mixer mixer{VehicleOptions{}};
  const MixResult mix = mixer.Mix(24.0, Eigen::Vector3d(0, 0, 0.1));
  EXPECT_NEAR(mix.thrusts[0], mix.thrusts[1], 1e-12);  // front-right, rear-left
  EXPECT_NEAR(mix.thrusts[2], mix.thrusts[3], 1e-12);  // front-left, rear-right
  EXPECT_GT(mix.thrusts[2], mix.thrusts[0]);           // CW pair pushes the body +z
}

TEST(Mixer, YawGivesWayFirst) {
  const VehicleOptions vehicle;
  const Mixer mixer(vehicle);
  // a roll demand that nearly uses the range, plus a large yaw demand
  const Eigen::Vector3d torque(3.5, 0.0, 0.5);
  const MixResult mix = mixer.Mix(4.0 * vehicle.HoverThrustPerRotor(), torque);
  const Eigen::Vector4d wrench = mixer.Wrench(mix.thrusts);
  EXPECT_EQ(mix.roll_pitch_scale, 1.0);
  EXPECT_NEAR(wrench[1], torque.x(), 1e-9);  // roll delivered in full
  EXPECT_LT(mix.yaw_scale, 1.0);
  EXPECT_NEAR(wrench[3], mix.yaw_scale * torque.z(), 1e-9);
  for (double t : mix.thrusts) {
    EXPECT_GE(t, vehicle.thrust_min);
    EXPECT_LE(t, vehicle.thrust_max);
  }
}

TEST(Mixer, ExcessRollIsScaledAndCollectiveShifted) {
  const VehicleOptions vehicle;
  const Mixer mixer(vehicle);
  const MixResult mix = mixer.Mix(4.0 * vehicle.thrust_max, Eigen::Vector3d(20.0, 0.0, 0.0));
  EXPECT_LT(mix.roll_pitch_scale, 1.0);
  EXPECT_TRUE(mix.collective_shifted);
  for (double t : mix.thrusts) {
    EXPECT_GE(t, vehicle.thrust_min - 1e-12);
    EXPECT_LE(t, vehicle.thrust_max + 1e-12);
  }
  // the roll that is delivered points the demanded way
  EXPECT_GT(mixer.Wrench(mix.thrusts)[1], 0.0);
}

}  // namespace
}  // namespace lander::sim
