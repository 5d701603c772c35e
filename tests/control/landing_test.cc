// landing in MuJoCo on ground truth: final descent, touchdown detection from the estimate,
// motor cut, and the vehicle resting on its four feet.
#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/control/position_controller.h"
#include "autonomy/planning/landing_planner.h"
#include "sim/simulator.h"
#include "tests/control/segments.h"
#include "tests/control/sim_harness.h"
#include "tests/support/planning_scene.h"

namespace lander::control::testing {
namespace {

struct LandingResult {
  double max_sink_last_metre = 0.0;  // m/s, true sink speed while the feet were < 1 m up
  double detected_at = NAN;          // s, when the controller declared touchdown
  bool motors_off_after = true;      // every setpoint after the detection was kMotorsOff
};

// flies until landed (or the time runs out), then two seconds more
LandingResult FlyLanding(sim::Simulator& sim, PositionController& controller, double seconds,
                         double site_z) {
  LandingResult r;
  const double gear = sim.options().vehicle.gear_height;
  Fly(
      sim, controller, seconds,
      [&](const sim::Simulator& s) {
        if (s.truth().p_W.z() - gear - site_z < 1.0 && s.contacts().touchdown_count == 0) {
          r.max_sink_last_metre = std::max(r.max_sink_last_metre, -s.truth().v_W.z());
        }
      },
      [&](const sim::Simulator& s, const msgs::AttitudeThrustSetpoint& setpoint) {
        if (controller.mode() == ControlMode::kLanded && std::isnan(r.detected_at)) {
          r.detected_at = s.truth().t;
        }
        if (!std::isnan(r.detected_at) &&
            setpoint.mode != msgs::AttitudeThrustSetpoint::Mode::kMotorsOff) {
          r.motors_off_after = false;
        }
      });
  return r;
}

void ExpectRestingOnFourFeet(const sim::Simulator& sim) {
  const sim::ContactReport& contacts = sim.contacts();
  EXPECT_EQ(contacts.touchdown_count, 1);  // no bounce
  EXPECT_EQ(contacts.FeetInContact(), 4);
  EXPECT_FALSE(contacts.ever_crash_contact) << contacts.first_crash_part;
  EXPECT_FALSE(contacts.ever_leg_contact);
  EXPECT_LT(sim.truth().v_W.norm(), 0.01);
  EXPECT_LT(TiltOf(sim.truth().q_W_B), 0.5 * M_PI / 180);
}

TEST(Landing, DescentOntoFlatGroundDetectsTouchdownAndCutsTheMotors) {
  sim::SimOptions options;
  options.start.p_W = Eigen::Vector3d(0, 0, 4);
  sim::Simulator sim(options, sim::FlatWorld());
  PositionController controller(OptionsFor(options));
  const double gear = options.vehicle.gear_height;
  controller.Hold(Eigen::Vector3d(0, 0, 4), 0.0);
  ASSERT_TRUE(Fly(sim, controller, 4.0));

  // straight down at up to 1 m/s onto the ground point under the vehicle
  RestToRestSegments descent;
  descent.waypoints_W = {Eigen::Vector3d(0, 0, 4), Eigen::Vector3d(0, 0, gear)};
  descent.durations = RestToRestSegments::DurationsFor(descent.waypoints_W, 1.0);
  descent.t0 = sim.time();
  controller.Land(descent, Eigen::Vector3d::Zero());
  const LandingResult r = FlyLanding(sim, controller, 15.0, 0.0);

  const sim::ContactReport& contacts = sim.contacts();
  std::cout << "descent: impact " << -contacts.impact_velocity_W.z() << " m/s, sink in the last "
            << "metre <= " << r.max_sink_last_metre << " m/s, touchdown detected "
            << r.detected_at - contacts.touchdown_time << " s after contact\n";
  ASSERT_EQ(controller.mode(), ControlMode::kLanded);
  EXPECT_TRUE(r.motors_off_after);
  EXPECT_GE(r.detected_at, contacts.touchdown_time);  // never before the feet touch
  EXPECT_LE(-contacts.impact_velocity_W.z(), 0.5);
  EXPECT_LE(r.max_sink_last_metre, 0.5);
  ExpectRestingOnFourFeet(sim);
}

TEST(Landing, FlyToASlabAndLandOnItWithinTwentyCentimetres) {
  // a 3 m x 3 m slab, 0.6 m high; the controller alone, on a hand-made reference:
  // a straight line at up to 2 m/s to 2 m above the site, and a vertical descent onto it
  sim::WorldMjcf world = sim::FlatWorld();
  world.worldbody += R"(
    <geom name="slab" type="box" size="1.5 1.5 0.3" pos="8 4 0.3" rgba=".6 .6 .6 1"/>)";
  sim::SimOptions options;
  options.start.p_W = Eigen::Vector3d(0, 0, 3);  // hovering at the landing signal
  sim::Simulator sim(options, world);
  PositionController controller(OptionsFor(options));
  const double gear = options.vehicle.gear_height;
  const Eigen::Vector3d start(0, 0, 3);
  controller.Hold(start, 0.0);
  ASSERT_TRUE(Fly(sim, controller, 3.0));

  const Eigen::Vector3d site(8.3, 3.8, 0.6);
  const Eigen::Vector3d above = site + Eigen::Vector3d(0, 0, gear + 2.0);
  RestToRestSegments path;
  path.waypoints_W = {start, above, site + Eigen::Vector3d(0, 0, gear)};
  path.durations = RestToRestSegments::DurationsFor(path.waypoints_W, 2.0);
  path.t0 = sim.time();
  path.yaw = 0.5;
  controller.Land(path, site);
  const LandingResult r = FlyLanding(sim, controller, path.End() + 10.0, site.z());

  const sim::ContactReport& contacts = sim.contacts();
  const double miss = (sim.truth().p_W.head<2>() - site.head<2>()).norm();
  std::cout << "slab: " << miss << " m from the site, impact " << -contacts.impact_velocity_W.z()
            << " m/s, sink in the last metre <= " << r.max_sink_last_metre << " m/s\n";
  ASSERT_EQ(controller.mode(), ControlMode::kLanded);
  EXPECT_TRUE(r.motors_off_after);
  EXPECT_LE(miss, 0.2);
  EXPECT_NEAR(sim.truth().p_W.z(), site.z() + gear, 0.02);  // on the slab, not beside it
  EXPECT_LE(-contacts.impact_velocity_W.z(), 0.5);
  EXPECT_LE(r.max_sink_last_metre, 0.5);
  ExpectRestingOnFourFeet(sim);
}

// the whole landing of the paper's section III-D: RRT* on the OctoMap around a wall, pruning,
// minimum snap with optimised times, flown by the MPC and finished by the final descent
TEST(Landing, PlanAroundAWallAndLandOnASlabWithinTwentyCentimetres) {
  // a 3 m x 3 m slab 0.6 m high behind a 5 m wall that stands between it and the start
  sim::WorldMjcf world = sim::FlatWorld();
  world.worldbody += R"(
    <geom name="slab" type="box" size="1.5 1.5 0.3" pos="12 0 0.3" rgba=".6 .6 .6 1"/>
    <geom name="wall" type="box" size="0.5 6 2.5" pos="6 0 2.5" rgba=".5 .4 .4 1"/>)";
  // the planner's map of the same scene (the mapping module builds it from depth in flight)
  const std::vector<test_support::Box> boxes = {{{-50, -50, -1}, {50, 50, 0}},
                                                {{10.5, -1.5, 0}, {13.5, 1.5, 0.6}},
                                                {{5.5, -6, 0}, {6.5, 6, 5}}};
  const octomap::OcTree map =
      test_support::BuildScene(boxes, Eigen::Vector3d(-4, -10, -1), Eigen::Vector3d(18, 10, 10));

  sim::SimOptions options;
  options.start.p_W = Eigen::Vector3d(0, 0, 3);
  sim::Simulator sim(options, world);
  PositionController controller(OptionsFor(options));
  controller.Hold(Eigen::Vector3d(0, 0, 3.25), 0.0);
  ASSERT_TRUE(Fly(sim, controller, 3.0));

  const Eigen::Vector3d site(12.2, 0.3, 0.6);
  const planning::LandingPlan plan =
      planning::PlanLanding(map, FromTruth(sim.truth()), site, planning::LandingPlannerOptions{});
  ASSERT_EQ(plan.status, planning::LandingPlanStatus::kSuccess) << plan.message;
  // the path has to climb over or go round the wall: more than a straight line
  ASSERT_GE(plan.waypoints_W.size(), 3u);
  const planning::PolynomialTrajectory& trajectory = plan.trajectory;
  controller.Land([&trajectory](double t) { return trajectory.Sample(t); }, site);
  const LandingResult r =
      FlyLanding(sim, controller, plan.summary.trajectory_duration + 15.0, site.z());

  const sim::ContactReport& contacts = sim.contacts();
  const double miss = (sim.truth().p_W.head<2>() - site.head<2>()).norm();
  std::cout << "  measured: planned " << plan.waypoints_W.size() << " waypoints, "
            << plan.summary.trajectory_duration << " s; landed " << miss
            << " m from the site, impact " << -contacts.impact_velocity_W.z() << " m/s\n";
  ASSERT_EQ(controller.mode(), ControlMode::kLanded);
  EXPECT_LE(miss, 0.2);
  EXPECT_NEAR(sim.truth().p_W.z(), site.z() + options.vehicle.gear_height, 0.02);
  EXPECT_LE(-contacts.impact_velocity_W.z(), 0.5);
  EXPECT_LE(r.max_sink_last_metre, 0.5);
  EXPECT_TRUE(r.motors_off_after);
  ExpectRestingOnFourFeet(sim);
}

}  // namespace
}  // namespace lander::control::testing
