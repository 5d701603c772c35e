// the vehicle, motors off, dropped onto every preset comes to rest on the surface: no explosion,
// no tunnelling.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/simulator.h"
#include "worlds/generator.h"
#include "worlds/ground_truth.h"

namespace lander::worlds {
namespace {

class DropOnPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(DropOnPreset, VehicleComesToRestAboveTheSurface) {
  const World world = Generate(Preset(GetParam()));
  const GroundTruth gt = GroundTruth::FromWorld(world.mjcf, world.area, GroundTruthOptions{});
  // spots spread over the area, some on rubble, slabs or clutter
  const Eigen::Vector2d spots[] = {{0, 0}, {9.3, 6.1}, {15.2, -13.8}, {-4.6, -21.3}};
  double lowest = HUGE_VAL;
  for (int r = 0; r < gt.frame().rows; ++r) {
    for (int c = 0; c < gt.frame().cols; ++c)
      lowest = std::min(lowest, static_cast<double>(gt.height().at<float>(r, c)));
  }
  for (const Eigen::Vector2d& xy : spots) {
    // 1.5 m above the highest surface under the vehicle's span
    double top = -HUGE_VAL;
    for (double dx = -0.6; dx <= 0.6; dx += 0.05) {
      for (double dy = -0.6; dy <= 0.6; dy += 0.05)
        top = std::max(top, gt.HeightAt(xy.x() + dx, xy.y() + dy));
    }
    sim::SimOptions options;
    options.start.p_W = Eigen::Vector3d(xy.x(), xy.y(), top + 1.5);
    sim::Simulator sim(options, world.mjcf);  // motors off: the default setpoint
    // it may land high and tumble down (off a slab, down a heap), but never gain more energy
    // than the fall to the lowest ground
    const double fall = options.start.p_W.z() + options.vehicle.gear_height - lowest;
    const double max_speed = std::sqrt(2 * sim::kGravity * fall) + 0.5;
    double fastest = 0;
    for (int k = 0; k < 3500; ++k) {  // 7 s
      sim.Step();
      ASSERT_EQ(sim.status(), sim::SimStatus::kOk) << GetParam() << " at " << xy.transpose();
      fastest = std::max(fastest, sim.truth().v_W.norm());
    }
    const sim::VehicleTruth& t = sim.truth();
    EXPECT_LT(fastest, max_speed) << "explosion at " << xy.transpose();
    EXPECT_LT(t.v_W.norm(), 0.05) << "still moving at " << xy.transpose();
    EXPECT_LT(t.omega_B.norm(), 0.2) << "still turning at " << xy.transpose();
    EXPECT_LT((t.p_W.head<2>() - xy).norm(), 10.0) << "flung away from " << xy.transpose();
    // above the surface: the body centre over the ground-truth top surface beneath it
    const double surface = gt.HeightAt(t.p_W.x(), t.p_W.y());
    EXPECT_GT(t.p_W.z(), surface - 0.02) << "tunnelled at " << xy.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, DropOnPreset,
                         ::testing::Values("collapsed_block", "rubble_field", "flat_control"));

}  // namespace
}  // namespace lander::worlds
