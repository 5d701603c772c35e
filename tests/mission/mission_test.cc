#include "autonomy/mission/mission.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "autonomy/mission/energy_model.h"
#include "tests/mission/scripted_mission.h"

namespace lander::mission {
namespace {

using testing::ScriptedMission;
using testing::Site;
using testing::SmallSurvey;

constexpr double kLongEnough = 400.0;  // s, far beyond any scripted flight here

// the decisions form one chain of states, each with a reason
void ExpectWellFormedLog(const Mission& mission) {
  const std::vector<DecisionLogEntry>& log = mission.decisions();
  if (std::getenv("LANDER_PRINT_DECISIONS")) {  // for reading a scripted flight's log by hand
    for (const DecisionLogEntry& e : log) {
      std::cout << e.t << " " << ToString(e.from) << " -> " << ToString(e.to) << " ["
                << ToString(e.trigger) << "] " << e.reason << "\n";
    }
  }
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.front().from, MissionState::kIdle);
  for (size_t i = 0; i < log.size(); ++i) {
    EXPECT_FALSE(log[i].reason.empty()) << "decision " << i;
    if (i > 0) {
      EXPECT_EQ(log[i].from, log[i - 1].to) << "decision " << i << ": " << log[i].reason;
      EXPECT_GE(log[i].t, log[i - 1].t);
    }
  }
  EXPECT_EQ(log.back().to, mission.state());
}

bool LogHas(const Mission& mission, const std::string& text) {
  for (const DecisionLogEntry& e : mission.decisions()) {
    if (e.reason.find(text) != std::string::npos) return true;
  }
  return false;
}

// the decision that chose the site being flown to
const DecisionLogEntry* ChoiceOf(const Mission& mission) {
  for (const DecisionLogEntry& e : mission.decisions()) {
    if (e.to == MissionState::kApproach) return &e;
  }
  return nullptr;
}

TEST(Mission, TakesOffThenFliesTheLawnMowerAtTheSurveySpeed) {
  ScriptedMission run(SmallSurvey());
  ASSERT_TRUE(run.RunUntilState(10.0, MissionState::kTakeoff));
  ASSERT_TRUE(run.RunUntilState(20.0, MissionState::kSurvey));
  EXPECT_NEAR(run.p_W().z(), 2.0, 0.5);  // the takeoff altitude above launch
  const LegPath& survey = run.mission().survey_path();
  // along a lane the reference cruises at the paper's 0.5 m/s, at the survey altitude
  double peak = 0.0;
  for (double t = survey.start_time(); t < survey.end_time(); t += 0.1) {
    const msgs::TrajectorySample s = survey.Sample(t);
    if (std::abs(s.p_W.z() - 5.0) < 1e-9 && s.v_W.y() == 0.0) peak = std::max(peak, s.v_W.norm());
  }
  EXPECT_NEAR(peak, 0.5, 1e-9);
  // no signal: it flies the whole path and hovers at its end
  ASSERT_TRUE(run.RunUntil(kLongEnough, [&] { return run.t() > survey.end_time() + 5.0; }));
  EXPECT_EQ(run.mission().state(), MissionState::kSurvey);
  EXPECT_NEAR((run.p_W() - Eigen::Vector3d(0.0, 4.0, 5.0)).norm(), 0.0, 1e-6);  // last corner
  EXPECT_TRUE(LogHas(run.mission(), "survey over: hovering"));
  ExpectWellFormedLog(run.mission());
}

TEST(Mission, PlannedSignalLandsAtTheSiteTheOperatorPickedById) {
  ScriptedMission run(SmallSurvey());
  run.sites = {Site(3, {2.0, 1.0, 0.0}), Site(7, {8.0, 3.0, 0.5}), Site(9, {5.0, 2.0, 0.0})};
  run.RunFor(15.0);
  run.mission().OnOperator({run.t(), OperatorCommand::kLandAtSite, 7, {}});
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kPlanned);
  ASSERT_TRUE(run.mission().chosen_site_id().has_value());
  EXPECT_EQ(*run.mission().chosen_site_id(), 7);
  EXPECT_NEAR((run.p_W().head<2>() - Eigen::Vector2d(8.0, 3.0)).norm(), 0.0, 0.05);
  EXPECT_TRUE(std::isfinite(run.mission().touchdown_time()));
  EXPECT_TRUE(LogHas(run.mission(), "operator picked site 7"));
  // it passed approach and the vertical descent on the way
  EXPECT_TRUE(LogHas(run.mission(), "vertical descent"));
  ExpectWellFormedLog(run.mission());
  // once landed, a later command changes nothing
  run.mission().OnOperator({run.t(), OperatorCommand::kLandAtSite, 3, {}});
  run.Step();
  EXPECT_EQ(run.mission().state(), MissionState::kLanded);
  EXPECT_EQ(*run.mission().chosen_site_id(), 7);
  EXPECT_TRUE(LogHas(run.mission(), "operator command ignored: the mission is in landed"));
}

// the planner's compute time (onboard.latency.planner): the vehicle holds its hover until the
// plan comes, so a 2 s planner holds it 2 s longer before the approach than an instant one, and
// the plan is flown from its beginning when it arrives
TEST(Mission, APlannerLatencyHoldsTheHoverThatMuchLongerBeforeTheApproach) {
  struct Flight {
    double hold = 0.0;                // s from the signal's hold to the approach
    Eigen::Vector3d held_at, from_W;  // m, where it held, where the approach began
  };
  const auto fly = [](double latency) {
    ScriptedMission run(SmallSurvey(), Eigen::Vector3d::Zero(), latency);
    run.sites = {Site(7, {8.0, 3.0, 0.5})};
    run.RunFor(15.0);
    run.mission().OnOperator({run.t(), OperatorCommand::kLandAtSite, 7, {}});
    Flight f;
    EXPECT_TRUE(run.RunUntil(kLongEnough, [&] {
      return run.mission().state() == MissionState::kSelectSite ||
             run.mission().state() == MissionState::kApproach;
    }));
    f.held_at = run.p_W();
    EXPECT_TRUE(run.RunUntilState(kLongEnough, MissionState::kApproach));
    f.from_W = run.p_W();
    EXPECT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
    EXPECT_NEAR((run.p_W().head<2>() - Eigen::Vector2d(8.0, 3.0)).norm(), 0.0, 0.05);
    ExpectWellFormedLog(run.mission());
    double select_t = NAN;
    for (const DecisionLogEntry& e : run.mission().decisions()) {
      if (e.to == MissionState::kSelectSite && std::isnan(select_t)) select_t = e.t;
    }
    f.hold = ChoiceOf(run.mission())->t - select_t;
    return f;
  };
  const Flight instant = fly(0.0), two_seconds = fly(2.0);
  std::printf("  measured: hover before the approach %.2f s (planner instant), %.2f s (2 s)\n",
              instant.hold, two_seconds.hold);
  EXPECT_NEAR(two_seconds.hold - instant.hold, 2.0, ScriptedMission::kDt + 1e-9);
  // it held where it was when the signal came, and the approach began there
  EXPECT_NEAR((two_seconds.from_W - two_seconds.held_at).norm(), 0.0, 0.05);
}

// the launch point is the vehicle's own idea: the ground under its estimate at the alignment
TEST(Mission, TheLaunchPointComesFromTheAlignedEstimate) {
  const Eigen::Vector3d launch(0.7, -0.4, 0.0);
  ScriptedMission run(SmallSurvey(), launch);
  EXPECT_FALSE(run.mission().launch_W().has_value());
  ASSERT_TRUE(run.RunUntilState(10.0, MissionState::kTakeoff));
  ASSERT_TRUE(run.mission().launch_W().has_value());
  EXPECT_NEAR((*run.mission().launch_W() - launch).norm(), 0.0, 1e-12);
  // and the climb goes straight up from it
  ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
  EXPECT_NEAR((run.p_W().head<2>() - launch.head<2>()).norm(), 0.0, 1e-6);
}

TEST(Mission, PlannedSignalByPointPicksTheSiteNearestThePoint) {
  for (const auto& [point, expected] : std::vector<std::pair<Eigen::Vector3d, int>>{
           {{7.5, 2.5, 0.0}, 7}, {{1.0, 0.0, 0.0}, 3}, {{5.2, 2.4, 3.0}, 9}}) {
    ScriptedMission run(SmallSurvey());
    run.sites = {Site(3, {2.0, 1.0, 0.0}), Site(7, {8.0, 3.0, 0.5}), Site(9, {5.0, 2.0, 0.0})};
    ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
    run.mission().OnOperator({run.t(), OperatorCommand::kLandNearPoint, 0, point});
    ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
    ASSERT_TRUE(run.mission().chosen_site_id().has_value());
    EXPECT_EQ(*run.mission().chosen_site_id(), expected) << point.transpose();
    ExpectWellFormedLog(run.mission());
  }
}

// a site steeper than the vehicle stands on is never chosen, however near the point: the one
// beyond it is, and at exactly the limit a site still counts
TEST(Mission, ASiteSteeperThanTheVehicleStandsOnIsNeverChosen) {
  for (const auto& [slope, expected] : std::vector<std::pair<double, int>>{{12.0, 9}, {8.0, 3}}) {
    ScriptedMission run(SmallSurvey());
    ASSERT_EQ(MissionOptions{}.max_site_slope_deg, 8.0);
    perception::LandingSite steep = Site(3, {2.0, 1.0, 0.0});
    steep.slope_deg = slope;
    run.sites = {steep, Site(9, {5.0, 2.0, 0.0})};
    ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
    run.mission().OnOperator({run.t(), OperatorCommand::kLandNearPoint, 0, {1.0, 0.0, 0.0}});
    ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
    ASSERT_TRUE(run.mission().chosen_site_id().has_value());
    EXPECT_EQ(*run.mission().chosen_site_id(), expected) << slope;
  }
}

TEST(Mission, OperatorAskingForASiteNeverListedIsIgnored) {
  ScriptedMission run(SmallSurvey());
  run.sites = {Site(3, {2.0, 1.0, 0.0})};
  ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
  run.mission().OnOperator({run.t(), OperatorCommand::kLandAtSite, 42, {}});
  run.RunFor(5.0);
  EXPECT_EQ(run.mission().state(), MissionState::kSurvey);
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kNone);
  EXPECT_TRUE(LogHas(run.mission(), "site 42, which was never listed: ignored"));
}

// the energy to reach a site, written out here from the model's definition
double Energy(const MissionOptions& o, double power, const Eigen::Vector3d& p,
              const Eigen::Vector3d& s) {
  const double dz = s.z() - p.z();
  return power * ((s - p).head<2>().norm() / o.energy.cruise_speed +
                  std::abs(dz) / o.energy.vertical_speed) +
         std::max(0.0, dz) * o.energy.mass * o.energy.gravity / o.energy.climb_efficiency;
}

TEST(Mission, LowBatteryPicksTheSiteCheapestToReachByTheEnergyModel) {
  MissionOptions options = SmallSurvey();
  ScriptedMission run(options);
  // the nearest site lies on the ground; a site farther off stands on a 4 m block right under
  // the survey altitude: far less descent, so less energy
  run.sites = {Site(1, {5.0, 1.5, 0.0}, 0.9), Site(2, {8.0, 2.0, 4.0}, 0.7),
               Site(4, {20.0, 10.0, 0.0}, 0.95)};
  run.RunFor(15.0);
  msgs::BatteryStatus battery;
  battery.t = run.t();
  battery.state_of_charge = 0.5;
  battery.power = 310.0;
  run.mission().OnBattery(battery);
  run.Step();
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kNone);  // above the threshold
  battery.state_of_charge = 0.25;
  run.mission().OnBattery(battery);
  const Eigen::Vector3d p_at_signal = run.p_W();
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kLowBattery);
  // the expected site from the model's definition, at the position the signal came at
  int cheapest = -1;
  double best = std::numeric_limits<double>::infinity();
  int nearest = -1;
  double nearest_distance = std::numeric_limits<double>::infinity();
  for (const perception::LandingSite& s : run.sites) {
    const double e = Energy(options, 310.0, p_at_signal, s.p_W);
    if (e < best) best = e, cheapest = s.id;
    const double d = (s.p_W - p_at_signal).head<2>().norm();
    if (d < nearest_distance) nearest_distance = d, nearest = s.id;
  }
  ASSERT_NE(cheapest, nearest);  // the scene tells energy from horizontal distance
  ASSERT_TRUE(run.mission().chosen_site_id().has_value());
  EXPECT_EQ(*run.mission().chosen_site_id(), cheapest);
  EXPECT_EQ(cheapest, 2);
  const DecisionLogEntry* choice = ChoiceOf(run.mission());
  ASSERT_NE(choice, nullptr);
  EXPECT_EQ(choice->trigger, LandingTrigger::kLowBattery);
  EXPECT_NE(choice->reason.find("J to reach"), std::string::npos) << choice->reason;
  EXPECT_TRUE(LogHas(run.mission(), "state of charge 0.250 below 0.300"));
  ExpectWellFormedLog(run.mission());
}

TEST(Mission, CommsLossAfterTheTimeoutPicksTheSiteClosestToTheRemoteStation) {
  MissionOptions options = SmallSurvey();
  options.remote_station_W = Eigen::Vector3d(30.0, 0.0, 0.0);
  options.comms_loss_timeout = 4.0;
  ScriptedMission run(options);
  run.sites = {Site(1, {2.0, 1.0, 0.0}, 0.95), Site(5, {9.0, 3.5, 0.0}, 0.6),
               Site(6, {9.0, 0.5, 0.0}, 0.7)};
  run.RunFor(12.0);
  const double lost_at = run.t();
  // a short dropout that comes back before the timeout does nothing
  run.mission().OnLink({lost_at, false});
  run.RunFor(3.0);
  run.mission().OnLink({run.t(), true});
  run.Step();
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kNone);
  // then down for good
  const double down_at = run.t();
  run.mission().OnLink({down_at, false});
  run.RunFor(options.comms_loss_timeout - 0.1);
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kNone);
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kCommsLoss);
  ASSERT_TRUE(run.mission().chosen_site_id().has_value());
  EXPECT_EQ(*run.mission().chosen_site_id(), 6);  // 21.0 m from the station; site 5 is 21.3 m
  const DecisionLogEntry* choice = ChoiceOf(run.mission());
  ASSERT_NE(choice, nullptr);
  EXPECT_GE(choice->t, down_at + options.comms_loss_timeout - 1e-9);
  EXPECT_NE(choice->reason.find("from the remote station"), std::string::npos);
  ExpectWellFormedLog(run.mission());
}

TEST(Mission, NoSiteKeepsSurveyingThenReturnsToLaunchAndLandsThere) {
  const Eigen::Vector3d launch(1.0, -1.0, 0.2);
  ScriptedMission run(SmallSurvey(), launch);
  run.RunFor(15.0);
  run.mission().OnOperator({run.t(), OperatorCommand::kLandNearPoint, 0, {5.0, 2.0, 0.0}});
  run.Step();
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kPlanned);
  EXPECT_EQ(run.mission().state(), MissionState::kSurvey);
  EXPECT_TRUE(LogHas(run.mission(), "no site known yet: keep surveying"));
  const double survey_end = run.mission().survey_path().end_time();
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kReturnToLaunch));
  EXPECT_GE(run.t(), survey_end);  // it flew the whole survey first
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_FALSE(run.mission().chosen_site_id().has_value());
  EXPECT_NEAR((run.p_W().head<2>() - launch.head<2>()).norm(), 0.0, 0.05);
  ExpectWellFormedLog(run.mission());
}

TEST(Mission, APendingSignalTakesTheFirstSiteThatAppears) {
  ScriptedMission run(SmallSurvey());
  run.RunFor(12.0);
  run.mission().OnOperator({run.t(), OperatorCommand::kLandNearPoint, 0, {0.0, 0.0, 0.0}});
  run.RunFor(5.0);
  EXPECT_EQ(run.mission().state(), MissionState::kSurvey);
  run.sites = {Site(11, {6.0, 2.0, 0.0})};
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_EQ(run.mission().chosen_site_id().value_or(-1), 11);
}

TEST(Mission, NoSiteAndThePlannerFailingHomeStillLandsAtLaunchOnTheStraightLine) {
  ScriptedMission run(SmallSurvey());
  run.launch_plan_fails = true;
  msgs::BatteryStatus battery;
  battery.state_of_charge = 0.1;
  run.RunFor(15.0);
  run.mission().OnBattery(battery);
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kReturnToLaunch));
  EXPECT_TRUE(LogHas(run.mission(), "straight-line fallback"));
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_NEAR(run.p_W().head<2>().norm(), 0.0, 0.05);
  ExpectWellFormedLog(run.mission());
}

TEST(Mission, PlannerFailureTriesTheNextSiteByTheSameRule) {
  ScriptedMission run(SmallSurvey());
  run.sites = {Site(3, {2.0, 1.0, 0.0}), Site(7, {8.0, 3.0, 0.0}), Site(9, {5.0, 2.0, 0.0})};
  run.failing_sites = {7, 9};
  ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
  // nearest to the point: 7, then 9, then 3
  run.mission().OnOperator({run.t(), OperatorCommand::kLandNearPoint, 0, {8.5, 3.0, 0.0}});
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_EQ(run.mission().chosen_site_id().value_or(-1), 3);
  ASSERT_EQ(run.plans_requested.size(), 3u);
  EXPECT_EQ(run.plans_requested[0], run.sites[1].p_W);
  EXPECT_EQ(run.plans_requested[1], run.sites[2].p_W);
  EXPECT_EQ(run.plans_requested[2], run.sites[0].p_W);
  EXPECT_EQ(run.mission().tried_sites(), (std::set<int>{3, 7, 9}));
  EXPECT_TRUE(LogHas(run.mission(), "plan to site 7"));
  EXPECT_TRUE(LogHas(run.mission(), "trying the next site"));
  ExpectWellFormedLog(run.mission());
}

// a failed site's neighbours share what failed it: the next plan goes farther than the radius
TEST(Mission, SitesNearAFailedOneAreNotTried) {
  ScriptedMission run(SmallSurvey());
  // 7 and its neighbours 8 (1 m away) and 9 (1.9 m) nearest the point; 3 is 6 m away
  run.sites = {Site(3, {2.0, 1.0, 0.0}), Site(7, {8.0, 3.0, 0.0}), Site(8, {8.0, 2.0, 0.0}),
               Site(9, {6.1, 3.0, 0.0})};
  run.failing_sites = {7};
  ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
  run.mission().OnOperator({run.t(), OperatorCommand::kLandNearPoint, 0, {8.5, 3.0, 0.0}});
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_EQ(run.mission().chosen_site_id().value_or(-1), 3);
  ASSERT_EQ(run.plans_requested.size(), 2u);
  EXPECT_EQ(run.plans_requested[0], run.sites[1].p_W);
  EXPECT_EQ(run.plans_requested[1], run.sites[0].p_W);
  EXPECT_TRUE(LogHas(run.mission(), "trying the next site more than 2.0 m away"));
  ExpectWellFormedLog(run.mission());
}

TEST(Mission, EverySiteFailingResumesTheSurveyThenReturnsToLaunch) {
  ScriptedMission run(SmallSurvey());
  run.sites = {Site(3, {2.0, 1.0, 0.0}), Site(7, {8.0, 3.0, 0.0})};
  run.failing_sites = {3, 7};
  run.RunFor(15.0);
  run.mission().OnOperator({run.t(), OperatorCommand::kLandAtSite, 3, {}});
  ASSERT_TRUE(run.RunUntil(kLongEnough, [&] { return run.mission().tried_sites().size() == 2; }));
  run.Step();
  EXPECT_EQ(run.mission().state(), MissionState::kSurvey);
  EXPECT_TRUE(LogHas(run.mission(), "resume the survey"));
  // what is left of the lawn mower ends at its last corner, as the uninterrupted one does
  EXPECT_NEAR((run.mission().survey_path().end_W() - Eigen::Vector3d(0.0, 4.0, 5.0)).norm(), 0.0,
              1e-9);
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kReturnToLaunch));
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_NEAR(run.p_W().head<2>().norm(), 0.0, 0.05);
  ExpectWellFormedLog(run.mission());
}

TEST(Mission, MaxSiteAttemptsBoundsThePlansTried) {
  MissionOptions options = SmallSurvey();
  options.max_site_attempts = 2;
  ScriptedMission run(options);
  for (int i = 0; i < 6; ++i) run.sites.push_back(Site(i, {1.0 + i, 1.0, 0.0}));
  run.failing_sites = {0, 1, 2, 3, 4, 5};
  ASSERT_TRUE(run.RunUntilState(30.0, MissionState::kSurvey));
  run.mission().OnOperator({run.t(), OperatorCommand::kLandNearPoint, 0, {0.0, 1.0, 0.0}});
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kReturnToLaunch));
  EXPECT_EQ(run.mission().plan_attempts(), 2);
  EXPECT_TRUE(LogHas(run.mission(), "gave up on sites after 2 failed plans"));
}

TEST(Mission, UnhealthyEstimateHoversThenLandsAtTheBestSiteWithinReach) {
  MissionOptions options = SmallSurvey();
  options.unhealthy_hover_time = 3.0;
  options.unhealthy_max_distance = 6.0;
  ScriptedMission run(options);
  // the best score is out of reach; of those within 6 m site 2 scores best
  run.sites = {Site(1, {3.0, 1.0, 0.0}, 0.75), Site(2, {5.0, 2.0, 0.0}, 0.85),
               Site(3, {30.0, 2.0, 0.0}, 0.99)};
  run.RunFor(18.0);
  ASSERT_EQ(run.mission().state(), MissionState::kSurvey);
  run.healthy = false;
  run.Step();
  const double went_bad = run.t() - ScriptedMission::kDt;
  EXPECT_EQ(run.mission().state(), MissionState::kHoldUnhealthy);
  const Eigen::Vector3d held = run.p_W();
  ASSERT_TRUE(run.RunUntil(kLongEnough,
                           [&] { return run.mission().state() != MissionState::kHoldUnhealthy; }));
  // it stood still for the hover time
  EXPECT_GE(run.t(), went_bad + options.unhealthy_hover_time - 1e-9);
  EXPECT_LT(run.t(), went_bad + options.unhealthy_hover_time + 2 * ScriptedMission::kDt);
  EXPECT_EQ(run.mission().state(), MissionState::kApproach);
  EXPECT_NEAR((run.p_W() - held).norm(), 0.0, 0.05);
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kUnhealthy);
  EXPECT_EQ(run.mission().chosen_site_id().value_or(-1), 2);
  EXPECT_TRUE(LogHas(run.mission(), "estimate unhealthy: stop and hover"));
  ExpectWellFormedLog(run.mission());
}

// a dead-reckoned estimate lands at what is reachable now: a site unseen round its hover point is
// given up, not looked at from above (the look flies on the drifting estimate)
TEST(Mission, UnhealthyEstimateNeverFliesUpToLookAtASite) {
  MissionOptions options = SmallSurvey();
  options.unhealthy_max_distance = 6.0;
  ScriptedMission run(options);
  run.sites = {Site(1, {3.0, 1.0, 0.0}, 0.75), Site(2, {5.0, 2.0, 0.0}, 0.85)};
  run.unseen_sites = {2};
  run.unseen_clear_height = options.site_look_height;  // a look would mend it
  run.RunFor(18.0);
  run.healthy = false;
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kUnhealthy);
  EXPECT_FALSE(LogHas(run.mission(), "look at it from"));
  EXPECT_EQ(run.mission().chosen_site_id().value_or(-1), 1);
}

TEST(Mission, UnhealthyEstimateWithNoSiteInReachReturnsToLaunch) {
  MissionOptions options = SmallSurvey();
  options.unhealthy_max_distance = 2.0;
  ScriptedMission run(options);
  run.sites = {Site(3, {30.0, 2.0, 0.0}, 0.99)};
  run.RunFor(18.0);
  run.healthy = false;
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kReturnToLaunch));
  EXPECT_TRUE(LogHas(run.mission(), "no site within reach"));
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_NEAR(run.p_W().head<2>().norm(), 0.0, 0.05);
}

TEST(Mission, SurveyEndCanLandAtTheBestScoredSite) {
  MissionOptions options = SmallSurvey();
  options.survey_end = SurveyEndAction::kLandAtBest;
  ScriptedMission run(options);
  run.sites = {Site(1, {3.0, 1.0, 0.0}, 0.75), Site(2, {5.0, 2.0, 0.0}, 0.91),
               Site(3, {9.0, 2.0, 0.0}, 0.80)};
  ASSERT_TRUE(run.RunUntilState(kLongEnough, MissionState::kLanded));
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kSurveyComplete);
  EXPECT_EQ(run.mission().chosen_site_id().value_or(-1), 2);
}

TEST(Mission, EmergencyReplacesAPlannedSignalStillWaitingForASite) {
  MissionOptions options = SmallSurvey();
  ScriptedMission run(options);
  run.RunFor(12.0);
  run.mission().OnOperator({run.t(), OperatorCommand::kLandNearPoint, 0, {0.0, 0.0, 0.0}});
  run.Step();
  msgs::BatteryStatus battery;
  battery.state_of_charge = 0.2;
  run.mission().OnBattery(battery);
  run.Step();
  EXPECT_EQ(run.mission().trigger(), LandingTrigger::kLowBattery);
  EXPECT_TRUE(LogHas(run.mission(), "replaces the pending planned signal"));
}

TEST(Mission, NoAlignmentWithinTheTimeoutFails) {
  MissionOptions options = SmallSurvey();
  options.alignment_timeout = 2.0;
  ScriptedMission run(options);
  run.aligned = false;
  ASSERT_TRUE(run.RunUntilState(10.0, MissionState::kFailed));
  EXPECT_GT(run.t(), 2.0);
  EXPECT_TRUE(LogHas(run.mission(), "did not align"));
}

TEST(Mission, SameInputsGiveTheSameDecisions) {
  auto fly = [] {
    ScriptedMission run(SmallSurvey());
    run.sites = {Site(3, {2.0, 1.0, 0.0}), Site(7, {8.0, 3.0, 0.0})};
    run.failing_sites = {7};
    run.RunFor(20.0);
    run.mission().OnOperator({run.t(), OperatorCommand::kLandNearPoint, 0, {8.0, 3.0, 0.0}});
    run.RunUntilState(kLongEnough, MissionState::kLanded);
    std::string log;
    for (const DecisionLogEntry& e : run.mission().decisions()) {
      log += std::to_string(e.t) + ToString(e.to) + e.reason + "\n";
    }
    return log;
  };
  EXPECT_EQ(fly(), fly());
}

}  // namespace
}  // namespace lander::mission
