// the grader on constructed worlds: the real vehicle dropped with its motors off onto MJCF
// ground, watched by the episode's LandingMonitor and scored by ScoreLanding on the ground truth
// the episode builds (GraderTruthOptions). each failure reason of ground-truth safety at rest,
// bounce and dropped contacts has a world that fails with it and one just inside its limit.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

#include "app/run/grader.h"
#include "app/run/landing_monitor.h"
#include "app/run/landing_score.h"
#include "app/run/world_source.h"
#include "app/scenario/scenario.h"
#include "sim/simulator.h"

namespace lander::run {
namespace {

// a level slab 4 m x 4 m whose top is at z = 0, on which the constructed pieces stand
std::string Slab() {
  return R"(
    <light name="sun" directional="true" pos="0 0 50" dir="0.3 0.2 -1" castshadow="false"/>
    <geom name="slab" type="box" size="2 2 0.1" pos="0 0 -0.1"/>)";
}

// an axis-aligned box of half sides hx, hy centred on (x, y), from z = bottom to z = top
std::string Box(const std::string& name, double x, double y, double hx, double hy, double bottom,
                double top) {
  std::ostringstream out;
  out << "\n    <geom name=\"" << name << "\" type=\"box\" size=\"" << hx << " " << hy << " "
      << (top - bottom) / 2 << "\" pos=\"" << x << " " << y << " " << (top + bottom) / 2 << "\"/>";
  return out.str();
}

struct Drop {
  LandingScore score;
  LandingObservation observation;
  double footprint_radius = 0.0;  // m, the grader's
};

struct DropOptions {
  int max_contacts = sim::kDefaultMaxContacts;
  // s of full thrust, level, from the first foot contact on: an autopilot that pushes off again
  // instead of cutting its motors (0: none)
  double hop_s = 0.0;
};

// the vehicle's feet start `height` above (0, 0, top) with its motors off; it falls, settles for
// the criteria's settle time, and is graded against the target (0, 0)
Drop DropOnto(const std::string& worldbody, double top, double height,
              const SuccessCriteria& criteria, const DropOptions& options = {}) {
  scenario::Scenario scenario;
  scenario.success = criteria;
  scenario.sim.start.p_W = Eigen::Vector3d(0, 0, top + height);
  scenario.sim.max_contacts = options.max_contacts;
  sim::WorldMjcf world;
  world.worldbody = worldbody;
  sim::Simulator sim(scenario.sim, world);
  msgs::AttitudeThrustSetpoint off;
  off.mode = msgs::AttitudeThrustSetpoint::Mode::kMotorsOff;
  msgs::AttitudeThrustSetpoint push;
  push.mode = msgs::AttitudeThrustSetpoint::Mode::kAttitude;
  push.thrust = 4 * scenario.sim.vehicle.thrust_max;
  sim.SetSetpoint(off);
  double first_contact = -1.0;

  const Eigen::AlignedBox2d area(Eigen::Vector2d(-1.9, -1.9), Eigen::Vector2d(1.9, 1.9));
  const worlds::GroundTruth truth =
      worlds::GroundTruth::FromModel(sim.model(), area, GraderTruthOptions(scenario));
  LandingMonitor monitor(criteria, scenario.sim.vehicle, truth);
  const LandingTarget target{TargetKind::kSite, Eigen::Vector3d(0, 0, top)};
  for (int k = 0; k < 6 * 500 && !monitor.done(); ++k) {
    sim.Step();
    const double t = sim.truth().t;
    if (first_contact < 0 && sim.contacts().FeetInContact() > 0) first_contact = t;
    const bool hopping = first_contact >= 0 && t < first_contact + options.hop_s;
    sim.SetSetpoint(hopping ? push : off);
    // the landing has begun from the start; the motors count as stopped once the hop is over
    monitor.Update(sim.truth(), sim.contacts(), true, !hopping && first_contact >= 0, target,
                   {sim.status() == sim::SimStatus::kDiverged, sim.contacts_dropped()});
  }
  Drop drop;
  drop.observation = monitor.observation();
  drop.score = ScoreLanding(drop.observation, truth, criteria);
  drop.footprint_radius = truth.options().safety.footprint_radius;
  return drop;
}

void Print(const char* what, const Drop& d) {
  std::printf(
      "  %-34s %-11s slope %.2f deg, roughness %.3f m, protrusion %.3f m, tilt %.1f deg, "
      "impact %.2f m/s, bounce %.3f m\n",
      what, ToString(d.score.reason), d.score.slope_deg, d.score.roughness_m, d.score.protrusion_m,
      d.score.tilt_deg, d.score.impact_speed_mps, d.score.max_bounce_m);
}

// four 8 cm (or 4 cm) blocks between the feet and the rotor tips: the vehicle stands level on
// the slab, but its rotors would come down over the debris
std::string Blocks(double top) {
  std::string s;
  int i = 0;
  for (const auto& [x, y] : {std::pair{0.4, 0.0}, {-0.4, 0.0}, {0.0, 0.4}, {0.0, -0.4}}) {
    s += Box("block" + std::to_string(i++), x, y, 0.05, 0.05, 0.0, top);
  }
  return s;
}

TEST(GraderWorld, TheGradersFootprintIsTheAirframes) {
  const Drop d = DropOnto(Slab(), 0.0, 0.02, SuccessCriteria{});
  const sim::VehicleOptions vehicle;
  EXPECT_DOUBLE_EQ(d.footprint_radius, vehicle.arm_length + vehicle.rotor_radius);
  EXPECT_TRUE(d.score.success) << d.score.detail;
}

TEST(GraderWorld, DebrisUnderTheRotorsFailsAsProtrusion) {
  SuccessCriteria criteria;
  const Drop high = DropOnto(Slab() + Blocks(0.08), 0.0, 0.02, criteria);
  Print("8 cm blocks", high);
  EXPECT_EQ(high.score.reason, FailureReason::kProtrusion) << high.score.detail;
  EXPECT_GT(high.score.protrusion_m, 0.05);
  EXPECT_NE(high.score.detail.find("protrusion"), std::string::npos);
  // the vehicle itself stood level on its feet: only ground truth under the footprint says no
  EXPECT_LT(high.score.tilt_deg, 1.0);

  const Drop low = DropOnto(Slab() + Blocks(0.04), 0.0, 0.02, criteria);
  Print("4 cm blocks", low);
  EXPECT_TRUE(low.score.success) << low.score.detail;
  EXPECT_LE(low.score.protrusion_m, 0.05);
}

// a square gap 0.2 m wide and `depth` deep in the slab, 0.4 m east of the vehicle: between the
// eastern feet and the rotor tips, a hole in the rubble that the vehicle's footprint spans
std::string Gap(double depth) {
  constexpr double kSide = 0.2, kX = 0.4;
  const double x0 = kX - kSide / 2, x1 = kX + kSide / 2, y = kSide / 2;
  return R"(
    <light name="sun" directional="true" pos="0 0 50" dir="0.3 0.2 -1" castshadow="false"/>)" +
         Box("floor", 0, 0, 2, 2, -depth - 0.1, -depth) +
         Box("west", (x0 - 2) / 2, 0, (x0 + 2) / 2, 2, -depth, 0) +
         Box("east", (x1 + 2) / 2, 0, (2 - x1) / 2, 2, -depth, 0) +
         Box("north", kX, (y + 2) / 2, kSide / 2, (2 - y) / 2, -depth, 0) +
         Box("south", kX, -(y + 2) / 2, kSide / 2, (2 - y) / 2, -depth, 0);
}

TEST(GraderWorld, AGapUnderTheFootprintFailsAsRough) {
  SuccessCriteria criteria;
  const Drop deep = DropOnto(Gap(0.2), 0.0, 0.02, criteria);
  Print("0.2 m deep gap beside the feet", deep);
  EXPECT_EQ(deep.score.reason, FailureReason::kRough) << deep.score.detail;
  EXPECT_GT(deep.score.roughness_m, 0.05);
  EXPECT_LE(deep.score.protrusion_m, 0.05);  // the surface falls away: nothing stands up
  EXPECT_LT(deep.score.tilt_deg, 1.0);

  const Drop shallow = DropOnto(Gap(0.04), 0.0, 0.02, criteria);
  Print("0.04 m deep gap beside the feet", shallow);
  EXPECT_TRUE(shallow.score.success) << shallow.score.detail;
  EXPECT_LE(shallow.score.roughness_m, 0.05);
}

// a slab 0.1 m thick tilted slope_deg about y, wide enough for the whole footprint; its top
// surface passes through (0, 0, kRampTop)
constexpr double kRampTop = 0.4;
std::string Tilted(double slope_deg) {
  const double tilt = slope_deg * M_PI / 180.0;
  std::ostringstream out;
  out << Slab() << "\n    <geom name=\"ramp\" type=\"box\" size=\"1.5 1.5 0.05\" pos=\"0 0 "
      << kRampTop - 0.05 / std::cos(tilt) << "\" euler=\"0 " << -tilt << " 0\"/>";
  return out.str();
}

TEST(GraderWorld, ASteepSlabFailsAsSlope) {
  // the tilt and impact limits are opened so the slope criterion is the one tested (a vehicle
  // standing on a 16 deg slab also tilts 16 deg)
  SuccessCriteria criteria;
  criteria.max_tilt_deg = 30.0;
  criteria.max_impact_speed_mps = 2.0;  // the uphill feet land first, the others swing down
  // the feet start level, 0.1 m above the slab's top under the body
  const Drop steep = DropOnto(Tilted(16.0), kRampTop, 0.1, criteria);
  Print("16 deg slab", steep);
  EXPECT_EQ(steep.score.reason, FailureReason::kSlope) << steep.score.detail;
  EXPECT_NEAR(steep.score.slope_deg, 16.0, 0.3);

  const Drop gentle = DropOnto(Tilted(14.0), kRampTop, 0.1, criteria);
  Print("14 deg slab", gentle);
  EXPECT_TRUE(gentle.score.success) << gentle.score.detail;
  EXPECT_NEAR(gentle.score.slope_deg, 14.0, 0.3);
}

TEST(GraderWorld, ALiftOffAfterTouchdownFailsAsBounce) {
  // an autopilot that pushes off at the first contact instead of cutting its motors: the impact
  // limit is opened so the bounce is what is tested
  SuccessCriteria criteria;
  criteria.max_impact_speed_mps = 10.0;
  const Drop hop = DropOnto(Slab(), 0.0, 0.02, criteria, {.hop_s = 0.1});
  Print("0.1 s push at touchdown", hop);
  EXPECT_EQ(hop.score.reason, FailureReason::kBounce) << hop.score.detail;
  EXPECT_GT(hop.score.max_bounce_m, 0.05);
  EXPECT_GT(hop.observation.touchdowns_after_landing, 1);

  const Drop twitch = DropOnto(Slab(), 0.0, 0.02, criteria, {.hop_s = 0.06});
  Print("0.06 s push at touchdown", twitch);
  EXPECT_TRUE(twitch.score.success) << twitch.score.detail;
  EXPECT_GT(twitch.score.max_bounce_m, 0.0);
  EXPECT_LE(twitch.score.max_bounce_m, 0.05);
}

TEST(GraderWorld, TheHardestFootContactIsTheImpact) {
  // the first contact is gentle (a 2 cm drop), the second, after the push, is not: the second
  // is the one judged
  SuccessCriteria criteria;
  criteria.max_impact_speed_mps = 10.0;
  const Drop hop = DropOnto(Slab(), 0.0, 0.02, criteria, {.hop_s = 0.1});
  const double first = std::sqrt(2 * sim::kGravity * 0.02);  // m/s at the first contact
  const double second = std::sqrt(2 * sim::kGravity * hop.score.max_bounce_m);
  EXPECT_GT(hop.score.impact_speed_mps, 1.5 * first);
  EXPECT_NEAR(hop.score.impact_speed_mps, second, 0.2 * second);
  SuccessCriteria strict;
  strict.max_impact_speed_mps = first + 0.2;
  EXPECT_EQ(DropOnto(Slab(), 0.0, 0.02, strict, {.hop_s = 0.1}).score.reason,
            FailureReason::kHardImpact);
  EXPECT_TRUE(DropOnto(Slab(), 0.0, 0.02, strict).score.success);
}

TEST(GraderWorld, DroppedContactsMakeTheRunAnError) {
  // a buffer of two contacts for four feet on the slab: mujoco drops the rest
  const Drop overflow = DropOnto(Slab(), 0.0, 0.02, SuccessCriteria{}, {.max_contacts = 2});
  EXPECT_TRUE(overflow.observation.contacts_dropped);
  EXPECT_EQ(overflow.score.reason, FailureReason::kContactsDropped) << overflow.score.detail;
  EXPECT_TRUE(overflow.score.error);
  EXPECT_FALSE(overflow.score.success);
  // the shipped size holds the same landing
  const Drop held = DropOnto(Slab(), 0.0, 0.02, SuccessCriteria{});
  EXPECT_FALSE(held.observation.contacts_dropped);
  EXPECT_FALSE(held.score.error);
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

TEST(Grader, TheDetectorsFootprintChangesNothingOfTheGrade) {
  const std::string file = std::string(LANDER_SCENARIOS_DIR) + "/collapsed_block_sim.yaml";
  const scenario::LoadResult shipped = scenario::LoadScenario(file);
  const scenario::LoadResult small =
      scenario::LoadScenario(file, {"detector.footprint_radius=0.25"});
  ASSERT_TRUE(shipped.ok() && small.ok());
  ASSERT_NE(shipped.scenario->onboard.footprint_radius, small.scenario->onboard.footprint_radius);

  const worlds::World world = BuildWorld(shipped.scenario->world);
  const worlds::GroundTruth a =
      worlds::GroundTruth::FromWorld(world.mjcf, world.area, GraderTruthOptions(*shipped.scenario));
  const worlds::GroundTruth b =
      worlds::GroundTruth::FromWorld(world.mjcf, world.area, GraderTruthOptions(*small.scenario));
  EXPECT_TRUE(SameBytes(a.height(), b.height()));
  EXPECT_TRUE(SameBytes(a.safety().slope, b.safety().slope));
  EXPECT_TRUE(SameBytes(a.safety().roughness, b.safety().roughness));
  EXPECT_TRUE(SameBytes(a.safety().protrusion, b.safety().protrusion));
  EXPECT_TRUE(SameBytes(a.safety().safe, b.safety().safe));
  EXPECT_EQ(a.options().safety.footprint_radius, shipped.scenario->sim.vehicle.FootprintRadius());

  // the same landing, graded in both: the same score, field by field
  LandingObservation o;
  o.target = TargetKind::kSite;
  o.target_W = Eigen::Vector3d(2.9, 2.9, 0);
  o.touched_down = o.settled = true;
  o.touchdown_p_W = o.settled_p_W = Eigen::Vector3d(2.9, 2.86, 0);
  o.impact_speed = 0.4;
  o.motors_off_time = 72.0;
  const LandingScore sa = ScoreLanding(o, a, shipped.scenario->success);
  const LandingScore sb = ScoreLanding(o, b, small.scenario->success);
  EXPECT_EQ(sa.success, sb.success);
  EXPECT_EQ(sa.reason, sb.reason);
  EXPECT_EQ(sa.detail, sb.detail);
  for (const auto& [x, y] : {std::pair{sa.slope_deg, sb.slope_deg},
                             {sa.roughness_m, sb.roughness_m},
                             {sa.protrusion_m, sb.protrusion_m},
                             {sa.touchdown_error_m, sb.touchdown_error_m}}) {
    EXPECT_EQ(std::memcmp(&x, &y, sizeof(double)), 0);
  }
}

}  // namespace
}  // namespace lander::run
