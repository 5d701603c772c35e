// the operator designates a structure (a point and a radius, nothing of its outline): the mission
// surveys that circle, then lands on the structure's top; a low battery meanwhile lands at once,
// on the structure when it knows a site there
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "autonomy/mission/mission.h"
#include "tests/mission/scripted_mission.h"

namespace lander::mission {
namespace {

using testing::ScriptedMission;
using testing::Site;
using testing::SmallSurvey;

constexpr double kLongEnough = 600.0;  // s

int Count(const Mission& mission, const std::string& text) {
  int n = 0;
  for (const DecisionLogEntry& e : mission.decisions())
    n += e.reason.find(text) != std::string::npos;
  return n;
}

bool LogHas(const Mission& mission, const std::string& text) { return Count(mission, text) > 0; }

const DecisionLogEntry* ChoiceOf(const Mission& mission) {
  for (const DecisionLogEntry& e : mission.decisions()) {
    if (e.to == MissionState::kApproach) return &e;
  }
  return nullptr;
}

OperatorCommand Structure(double t, const Eigen::Vector3d& point, double radius) {
  OperatorCommand command;
  command.t = t;
  command.kind = OperatorCommand::kLandOnStructure;
  command.point_W = point;
  command.radius = radius;
  return command;
}

// once the survey is under way the operator designates the building of BuildingScene (within
// 4 m of (20, 10)); true when the mission then lands
bool DesignateTheBuildingAndLand(ScriptedMission& run) {
  if (!run.RunUntilState(30.0, MissionState::kSurvey)) return false;
  run.mission().OnOperator(Structure(run.t(), {20.0, 10.0, 0.0}, 4.0));
  return run.RunUntilState(kLongEnough, MissionState::kLanded);
}

// a building 3 m high within 4 m of (20, 10): its top, a lower ledge with a better score, the
// street inside the circle and beside it, and a taller car roof just outside the circle
std::vector<perception::LandingSite> BuildingScene() {
  return {Site(1, {20.5, 10.5, 3.0}, 0.75), Site(2, {19.0, 9.5, 3.1}, 0.80),
          Site(3, {21.0, 8.0, 1.2}, 0.95),  Site(4, {23.5, 12.0, 0.0}, 0.99),
          Site(5, {14.0, 10.0, 0.0}, 0.90), Site(6, {25.0, 10.0, 3.5}, 0.97)};
}

TEST(StructureMission, SurveysTheDesignatedCircleThenLandsOnTheTopByHeightThenScore) {
  ScriptedMission run(SmallSurvey());
  run.sites = BuildingScene();
  ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
  run.mission().OnOperator(Structure(run.t(), {20.0, 10.0, 0.0}, 4.0));
  run.Step();
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kPlanned);
  EXPECT_TRUE(LogHas(run.mission(), "survey the designated structure"));
  // no site is chosen while the circle is surveyed, though sites inside it are known
  bool over_structure = false;
  while (run.mission().state() == MissionState::kSurvey && run.t() < kLongEnough) {
    run.Step();
    over_structure |= (run.p_W().head<2>() - Eigen::Vector2d(20, 10)).norm() < 1.5 &&
                      std::abs(run.p_W().z() - SmallSurvey().survey_altitude) < 0.1;
  }
  EXPECT_TRUE(over_structure) << "the survey flew over the designated circle";
  EXPECT_TRUE(LogHas(run.mission(), "designated structure surveyed"));
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  // the top (3.0 and 3.1 m: one 0.5 m band above the street at 0), then the better score: 2.
  // not the ledge's better score, not the street, not the taller roof outside the circle
  ASSERT_TRUE(run.mission().chosen_site_id().has_value());
  EXPECT_EQ(*run.mission().chosen_site_id(), 2);
  const DecisionLogEntry* choice = ChoiceOf(run.mission());
  ASSERT_NE(choice, nullptr);
  EXPECT_NE(choice->reason.find("3.10 m above the street"), std::string::npos) << choice->reason;
}

TEST(StructureMission, TheNextSiteAfterAFailedPlanIsTheNextOnTheTop) {
  MissionOptions options = SmallSurvey();
  options.failed_site_radius = 0.5;
  ScriptedMission run(options);
  run.sites = BuildingScene();
  run.failing_sites = {2};
  ASSERT_TRUE(DesignateTheBuildingAndLand(run));
  ASSERT_TRUE(run.mission().chosen_site_id().has_value());
  EXPECT_EQ(*run.mission().chosen_site_id(), 1);  // the other top site, then the ledge
}

int PlansTo(const ScriptedMission& run, const Eigen::Vector3d& site_W) {
  int n = 0;
  for (const Eigen::Vector3d& p : run.plans_requested) n += (p - site_W).norm() < 1e-9;
  return n;
}

// the top's best site (2, at 3.1 m) plans only from over it, site_look_height above it: what a
// downward camera that flew level with its hover points could not see
TEST(StructureMission, ASiteUnseenRoundItsHoverPointIsLookedAtFromAboveThenLandedOn) {
  const MissionOptions options = SmallSurvey();
  ScriptedMission run(options);
  run.sites = BuildingScene();
  run.unseen_sites = {2};
  run.unseen_clear_height = options.site_look_height;
  ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
  run.mission().OnOperator(Structure(run.t(), {20.0, 10.0, 0.0}, 4.0));
  // up from the survey (5 m) to 3.1 + 8 m, then across: over the site
  const Eigen::Vector3d look(19.0, 9.5, 3.1 + options.site_look_height);
  double nearest = std::numeric_limits<double>::infinity();
  while (run.mission().state() != MissionState::kLanded && run.t() < kLongEnough) {
    run.Step();
    nearest = std::min(nearest, (run.p_W() - look).norm());
  }
  ASSERT_EQ(run.mission().state(), MissionState::kLanded);
  EXPECT_LT(nearest, 1e-6) << "the vehicle flew to the look point";
  EXPECT_EQ(Count(run.mission(), "look at it from (19.00, 9.50, 11.10)"), 1);
  ASSERT_TRUE(run.mission().chosen_site_id().has_value());
  EXPECT_EQ(*run.mission().chosen_site_id(), 2);
  EXPECT_EQ(PlansTo(run, BuildingScene()[1].p_W), 2);  // before the look and after
}

TEST(StructureMission, ASiteStillUnseenAfterTheLookIsGivenUpNotLookedAtAgain) {
  ScriptedMission run(SmallSurvey());
  run.sites = BuildingScene();
  run.unseen_sites = {2};  // from everywhere
  ASSERT_TRUE(DesignateTheBuildingAndLand(run));
  EXPECT_EQ(Count(run.mission(), "look at it from"), 1);
  EXPECT_EQ(PlansTo(run, BuildingScene()[1].p_W), 2);
  ASSERT_TRUE(run.mission().chosen_site_id().has_value());
  EXPECT_NE(*run.mission().chosen_site_id(), 2);
}

TEST(StructureMission, ALookHeightOfZeroNeverLooks) {
  MissionOptions options = SmallSurvey();
  options.site_look_height = 0.0;
  ScriptedMission run(options);
  run.sites = BuildingScene();
  run.unseen_sites = {2};
  ASSERT_TRUE(DesignateTheBuildingAndLand(run));
  EXPECT_EQ(Count(run.mission(), "look at it from"), 0);
  EXPECT_EQ(PlansTo(run, BuildingScene()[1].p_W), 1);
}

// the top's best site (2) lies by the roof's edge, or on a slab across it: with the edge check on
// it is passed over for the other top site; off (the default), it is chosen
TEST(StructureMission, ASiteWithADropBesideItIsNeverChosenWithTheEdgeCheckOn) {
  for (const double clearance : {0.0, 1.0}) {
    MissionOptions options = SmallSurvey();
    options.edge_clearance = clearance;
    ScriptedMission run(options);
    run.sites = BuildingScene();
    run.edge_sites = {2};
    ASSERT_TRUE(DesignateTheBuildingAndLand(run));
    ASSERT_TRUE(run.mission().chosen_site_id().has_value());
    EXPECT_EQ(*run.mission().chosen_site_id(), clearance > 0.0 ? 1 : 2) << clearance;
    EXPECT_EQ(PlansTo(run, BuildingScene()[1].p_W), clearance > 0.0 ? 0 : 1) << clearance;
  }
}

TEST(StructureMission, NothingInsideTheCircleLandsAsNearItAsThereIs) {
  ScriptedMission run(SmallSurvey());
  run.sites = {Site(5, {14.0, 10.0, 0.0}, 0.90), Site(7, {30.0, 10.0, 0.0}, 0.99)};
  ASSERT_TRUE(DesignateTheBuildingAndLand(run));
  ASSERT_TRUE(run.mission().chosen_site_id().has_value());
  EXPECT_EQ(*run.mission().chosen_site_id(), 5);  // 6 m from the centre, 7 is 10 m
}

TEST(StructureMission, LowBatteryDuringItsSurveyLandsAtTheCheapestSiteOnTheStructure) {
  ScriptedMission run(SmallSurvey());
  run.sites = BuildingScene();
  ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
  run.mission().OnOperator(Structure(run.t(), {20.0, 10.0, 0.0}, 4.0));
  run.RunFor(5.0);
  ASSERT_EQ(run.mission().state(), MissionState::kSurvey);
  msgs::BatteryStatus battery;
  battery.t = run.t();
  battery.state_of_charge = 0.2;
  battery.power = 300.0;
  run.mission().OnBattery(battery);
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kLowBattery);
  ASSERT_TRUE(run.mission().chosen_site_id().has_value());
  // on the structure (inside the circle, a band above the street): 1, 2 or the ledge 3; the
  // car roof outside (6) and the street (4, 5) are not
  const int chosen = *run.mission().chosen_site_id();
  EXPECT_TRUE(chosen == 1 || chosen == 2 || chosen == 3) << chosen;
}

TEST(StructureMission, ADesignationWithoutARadiusIsIgnored) {
  ScriptedMission run(SmallSurvey());
  run.sites = BuildingScene();
  ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
  run.mission().OnOperator(Structure(run.t(), {20.0, 10.0, 0.0}, 0.0));
  run.RunFor(2.0);
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kNone);
  EXPECT_TRUE(LogHas(run.mission(), "without a finite point and a radius > 0: ignored"));
}

}  // namespace
}  // namespace lander::mission
