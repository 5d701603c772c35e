// landing scoring against analytic ground truth: planes of known slope, scripted contacts.
#include "app/run/landing_score.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "app/run/criteria.h"
#include "app/run/landing_monitor.h"

namespace lander::run {
namespace {

constexpr double kDeg = M_PI / 180.0;

// a 20 m x 20 m plane z = tan(slope) x centred on the origin, 0.05 m cells
worlds::GroundTruth Plane(double slope_deg) {
  worlds::MapFrame frame;
  frame.x_min = -10.0;
  frame.y_max = 10.0;
  frame.cell = 0.05;
  frame.rows = frame.cols = 400;
  cv::Mat height(frame.rows, frame.cols, CV_32F);
  for (int r = 0; r < frame.rows; ++r)
    for (int c = 0; c < frame.cols; ++c)
      height.at<float>(r, c) =
          static_cast<float>(std::tan(slope_deg * kDeg) * frame.CellCentre(r, c).x());
  worlds::GroundTruthOptions options;
  options.safety.max_slope_deg = 15.0;
  return worlds::GroundTruth::FromHeightMap(height, frame, options);
}

// a clean landing at (1, 2) on the site (1, 2)
LandingObservation GoodLanding() {
  LandingObservation o;
  o.target = TargetKind::kSite;
  o.target_W = Eigen::Vector3d(1, 2, 0);
  o.touched_down = true;
  o.touchdown_time = 50.0;
  o.touchdown_p_W = Eigen::Vector3d(1, 2, 0);
  o.impact_speed = 0.3;
  o.touchdowns_after_landing = 1;
  o.motors_off_time = 51.0;
  o.settled = true;
  o.settled_p_W = o.touchdown_p_W;
  o.end_time = 53.0;
  return o;
}

TEST(LandingScore, TiltIsTheAngleOfTheBodyAxisFromVertical) {
  EXPECT_NEAR(TiltDeg(Eigen::Quaterniond::Identity()), 0.0, 1e-9);
  const Eigen::Quaterniond rolled(Eigen::AngleAxisd(12 * kDeg, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(TiltDeg(rolled), 12.0, 1e-9);
  // yaw does not tilt
  const Eigen::Quaterniond yawed(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(TiltDeg(yawed * rolled), 12.0, 1e-9);
  const Eigen::Quaterniond upside_down(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(TiltDeg(upside_down), 180.0, 1e-9);
}

TEST(LandingScore, CleanLandingOnFlatGroundSucceeds) {
  const LandingScore s = ScoreLanding(GoodLanding(), Plane(0.0), SuccessCriteria{});
  EXPECT_TRUE(s.success) << s.detail;
  EXPECT_EQ(s.reason, FailureReason::kNone);
  EXPECT_NEAR(s.slope_deg, 0.0, 1e-3);
  EXPECT_NEAR(s.tilt_deg, 0.0, 1e-9);
  EXPECT_NEAR(s.touchdown_error_m, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.impact_speed_mps, 0.3);
  EXPECT_TRUE(s.site_gt_safe);
  EXPECT_TRUE(s.touchdown_gt_safe);
}

TEST(LandingScore, SlopeIsThePlaneFitUnderTheFootprint) {
  // 10 deg passes the 15 deg limit, 20 deg fails it; the fit recovers the plane's slope
  const LandingScore gentle = ScoreLanding(GoodLanding(), Plane(10.0), SuccessCriteria{});
  EXPECT_TRUE(gentle.success) << gentle.detail;
  EXPECT_NEAR(gentle.slope_deg, 10.0, 0.05);
  const LandingScore steep = ScoreLanding(GoodLanding(), Plane(20.0), SuccessCriteria{});
  EXPECT_FALSE(steep.success);
  EXPECT_EQ(steep.reason, FailureReason::kSlope);
  EXPECT_NEAR(steep.slope_deg, 20.0, 0.05);
  EXPECT_FALSE(steep.site_gt_safe);
}

TEST(LandingScore, SlopeIsTakenWhereTheVehicleCameToRest) {
  // a plane steep east of x = 5: touching down at x = 1 but sliding to x = 7 is a slope failure
  worlds::GroundTruth truth = Plane(0.0);
  cv::Mat height = truth.height().clone();
  const worlds::MapFrame frame = truth.frame();
  for (int r = 0; r < frame.rows; ++r)
    for (int c = 0; c < frame.cols; ++c) {
      const double x = frame.CellCentre(r, c).x();
      if (x > 5.0) height.at<float>(r, c) = static_cast<float>(std::tan(30 * kDeg) * (x - 5.0));
    }
  truth = worlds::GroundTruth::FromHeightMap(height, frame, truth.options());
  LandingObservation o = GoodLanding();
  o.settled_p_W = Eigen::Vector3d(7, 2, 0);
  const LandingScore s = ScoreLanding(o, truth, SuccessCriteria{});
  EXPECT_EQ(s.reason, FailureReason::kSlope);
  EXPECT_NEAR(s.slope_deg, 30.0, 0.1);
}

TEST(LandingScore, EachCriterionFailsWithItsReason) {
  const worlds::GroundTruth flat = Plane(0.0);
  const SuccessCriteria criteria;

  LandingObservation hard = GoodLanding();
  hard.impact_speed = 1.5;
  EXPECT_EQ(ScoreLanding(hard, flat, criteria).reason, FailureReason::kHardImpact);

  LandingObservation tilted = GoodLanding();
  tilted.settled_q_W_B = Eigen::AngleAxisd(25 * kDeg, Eigen::Vector3d::UnitY());
  const LandingScore tilt = ScoreLanding(tilted, flat, criteria);
  EXPECT_EQ(tilt.reason, FailureReason::kTilt);
  EXPECT_NEAR(tilt.tilt_deg, 25.0, 1e-9);

  LandingObservation far = GoodLanding();
  far.touchdown_p_W = Eigen::Vector3d(1 + 1.2, 2 + 0.5, 0.0);  // 1.3 m away
  const LandingScore off = ScoreLanding(far, flat, criteria);
  EXPECT_EQ(off.reason, FailureReason::kOffTarget);
  EXPECT_NEAR(off.touchdown_error_m, 1.3, 1e-12);

  LandingObservation crashed = GoodLanding();
  crashed.crash_contact = true;
  crashed.crash_part = "rotor0";
  const LandingScore crash = ScoreLanding(crashed, flat, criteria);
  EXPECT_EQ(crash.reason, FailureReason::kCrash);
  EXPECT_NE(crash.detail.find("rotor0"), std::string::npos);

  LandingObservation strut = GoodLanding();
  strut.leg_contact = true;
  EXPECT_EQ(ScoreLanding(strut, flat, criteria).reason, FailureReason::kNotOnFeet);

  LandingObservation no_site = GoodLanding();
  no_site.target = TargetKind::kNone;
  EXPECT_EQ(ScoreLanding(no_site, flat, criteria).reason, FailureReason::kNoSite);

  LandingObservation late = GoodLanding();
  late.motors_off_time = criteria.time_limit_s + 1.0;
  EXPECT_EQ(ScoreLanding(late, flat, criteria).reason, FailureReason::kTimeout);

  LandingObservation hovering = GoodLanding();
  hovering.touched_down = false;
  hovering.settled = false;
  const LandingScore hover = ScoreLanding(hovering, flat, criteria);
  EXPECT_EQ(hover.reason, FailureReason::kTimeout);
  EXPECT_TRUE(std::isnan(hover.slope_deg));

  LandingObservation unsettled = GoodLanding();
  unsettled.settled = false;
  EXPECT_EQ(ScoreLanding(unsettled, flat, criteria).reason, FailureReason::kTimeout);
  LandingObservation running = GoodLanding();
  running.motors_off_time = std::nan("");
  running.settled = false;
  EXPECT_EQ(ScoreLanding(running, flat, criteria).reason, FailureReason::kTimeout);

  // off the mapped surface the slope is unknown, which fails like a steep one
  LandingObservation outside = GoodLanding();
  outside.target_W = outside.touchdown_p_W = outside.settled_p_W = Eigen::Vector3d(50, 0, 0);
  EXPECT_EQ(ScoreLanding(outside, flat, criteria).reason, FailureReason::kSlope);
}

// the first criterion of the table that does not pass is the grader's reason
FailureReason FirstFailed(const std::vector<Criterion>& table) {
  for (const Criterion& c : table) {
    if (!c.passed) return c.reason;
  }
  return FailureReason::kNone;
}

TEST(SuccessCriteriaTable, ItsFirstFailureIsTheScoresReasonInEveryCase) {
  const worlds::GroundTruth flat = Plane(0.0), steep = Plane(20.0);
  const SuccessCriteria limits;
  std::vector<std::pair<LandingObservation, const worlds::GroundTruth*>> cases;
  cases.emplace_back(GoodLanding(), &flat);
  cases.emplace_back(GoodLanding(), &steep);
  LandingObservation o = GoodLanding();
  o.impact_speed = 1.5;
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.max_bounce = 0.2;
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.settled_q_W_B = Eigen::AngleAxisd(25 * kDeg, Eigen::Vector3d::UnitY());
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.touchdown_p_W = o.settled_p_W = Eigen::Vector3d(3, 2, 0);
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.crash_contact = true;
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.leg_contact = true;
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.target = TargetKind::kNone;
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.touched_down = false;
  o.settled = false;
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.settled = false;
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.motors_off_time = limits.time_limit_s + 1.0;
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.contacts_dropped = true;
  o.crash_contact = true;
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.diverged = true;
  cases.emplace_back(o, &flat);
  o = GoodLanding();
  o.target_W = o.touchdown_p_W = o.settled_p_W = Eigen::Vector3d(50, 0, 0);  // off the map
  cases.emplace_back(o, &flat);

  std::set<FailureReason> seen;
  for (const auto& [observation, truth] : cases) {
    const LandingScore score = ScoreLanding(observation, *truth, limits);
    const std::vector<Criterion> table = SuccessCriteriaTable(observation, score, limits);
    EXPECT_EQ(FirstFailed(table), score.reason) << score.detail;
    seen.insert(score.reason);
  }
  // every reason but protrusion and roughness (no analytic plane has them) was met
  EXPECT_GE(seen.size(), 11u);
}

TEST(SuccessCriteriaTable, EachThresholdIsTheScenariosAndEachMeasureTheScores) {
  const worlds::GroundTruth gentle = Plane(10.0);
  SuccessCriteria limits;
  limits.max_slope_deg = 12.0;
  limits.max_impact_speed_mps = 0.7;
  const LandingObservation o = GoodLanding();
  const LandingScore score = ScoreLanding(o, gentle, limits);
  const std::vector<Criterion> table = SuccessCriteriaTable(o, score, limits);
  ASSERT_EQ(table.size(), 15u);
  std::map<std::string, const Criterion*> by_name;
  for (const Criterion& c : table) by_name[c.name] = &c;
  ASSERT_EQ(by_name.size(), table.size()) << "names are unique";
  EXPECT_DOUBLE_EQ(by_name["slope"]->measured, score.slope_deg);
  EXPECT_DOUBLE_EQ(by_name["slope"]->threshold, 12.0);
  EXPECT_EQ(by_name["slope"]->unit, "deg");
  EXPECT_DOUBLE_EQ(by_name["impact_speed"]->measured, 0.3);
  EXPECT_DOUBLE_EQ(by_name["impact_speed"]->threshold, 0.7);
  EXPECT_DOUBLE_EQ(by_name["touchdown_error"]->measured, score.touchdown_error_m);
  EXPECT_TRUE(by_name["no_crash"]->condition);
  EXPECT_TRUE(std::isnan(by_name["no_crash"]->threshold));
  for (const Criterion& c : table) EXPECT_TRUE(c.passed) << c.name;
  EXPECT_TRUE(score.success);

  // in result.json: a condition's measured is a bool and its threshold null
  const nlohmann::ordered_json json = CriteriaJson(table);
  ASSERT_EQ(json.size(), table.size());
  EXPECT_EQ(json[2]["name"], "no_crash");
  EXPECT_EQ(json[2]["measured"], true);
  EXPECT_TRUE(json[2]["threshold"].is_null());
  EXPECT_EQ(json[11]["name"], "slope");
  EXPECT_DOUBLE_EQ(json[11]["threshold"].get<double>(), 12.0);
  EXPECT_EQ(json[11]["reason"], "slope");
}

TEST(SuccessCriteriaTable, EveryReasonHasWords) {
  for (FailureReason r :
       {FailureReason::kDiverged, FailureReason::kContactsDropped, FailureReason::kCrash,
        FailureReason::kNotOnFeet, FailureReason::kNoSite, FailureReason::kTimeout,
        FailureReason::kHardImpact, FailureReason::kBounce, FailureReason::kTilt,
        FailureReason::kSlope, FailureReason::kProtrusion, FailureReason::kRough,
        FailureReason::kOffTarget, FailureReason::kOffStructure})
    EXPECT_GT(std::string(ExplainReason(r)).size(), 20u) << ToString(r);
  EXPECT_STREQ(ExplainReason(FailureReason::kNone), "");
}

TEST(LandingScore, ReasonNamesAreStable) {
  // result.json and the Monte Carlo tables key on these strings
  EXPECT_STREQ(ToString(FailureReason::kNone), "none");
  EXPECT_STREQ(ToString(FailureReason::kCrash), "crash");
  EXPECT_STREQ(ToString(FailureReason::kTilt), "tilt");
  EXPECT_STREQ(ToString(FailureReason::kSlope), "slope");
  EXPECT_STREQ(ToString(FailureReason::kHardImpact), "hard_impact");
  EXPECT_STREQ(ToString(FailureReason::kOffTarget), "off_target");
  EXPECT_STREQ(ToString(FailureReason::kNoSite), "no_site");
  EXPECT_STREQ(ToString(FailureReason::kTimeout), "timeout");
  EXPECT_STREQ(ToString(FailureReason::kBounce), "bounce");
  EXPECT_STREQ(ToString(FailureReason::kRough), "rough");
  EXPECT_STREQ(ToString(FailureReason::kProtrusion), "protrusion");
  EXPECT_STREQ(ToString(FailureReason::kContactsDropped), "contacts_dropped");
  EXPECT_STREQ(ToString(FailureReason::kDiverged), "diverged");
}

TEST(LandingScore, AllFailureReasonsListsEveryReasonOnce) {
  // the gates of lander mc accept failures.<reason> for exactly these names
  const std::vector<FailureReason>& all = AllFailureReasons();
  // kOffStructure is the last enumerator: a reason added after it must be listed too
  EXPECT_EQ(all.size(), static_cast<size_t>(FailureReason::kOffStructure) + 1);
  std::set<std::string> names;
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(static_cast<size_t>(all[i]), i) << "out of the enum's order";
    EXPECT_STRNE(ToString(all[i]), "unknown");
    names.insert(ToString(all[i]));
  }
  EXPECT_EQ(names.size(), all.size());
}

TEST(LandingScore, BrokenPhysicsIsAnErrorWhateverElseHappened) {
  const worlds::GroundTruth flat = Plane(0.0);
  LandingObservation dropped = GoodLanding();
  dropped.contacts_dropped = true;
  const LandingScore d = ScoreLanding(dropped, flat, SuccessCriteria{});
  EXPECT_EQ(d.reason, FailureReason::kContactsDropped);
  EXPECT_TRUE(d.error);
  EXPECT_FALSE(d.success);
  // divergence is named even when the buffer also filled
  LandingObservation both = dropped;
  both.diverged = true;
  EXPECT_EQ(ScoreLanding(both, flat, SuccessCriteria{}).reason, FailureReason::kDiverged);
  EXPECT_TRUE(ScoreLanding(both, flat, SuccessCriteria{}).error);
  // a crash on broken physics is no evidence about the landing system either
  LandingObservation crashed = dropped;
  crashed.crash_contact = true;
  EXPECT_EQ(ScoreLanding(crashed, flat, SuccessCriteria{}).reason, FailureReason::kContactsDropped);
}

TEST(LandingScore, AReturnToLaunchIsScoredAgainstTheLaunchPoint) {
  LandingObservation home = GoodLanding();
  home.target = TargetKind::kLaunch;
  home.target_W = Eigen::Vector3d(0, 0, 0);
  home.touchdown_p_W = home.settled_p_W = Eigen::Vector3d(0.3, 0.4, 0);
  const LandingScore s = ScoreLanding(home, Plane(0.0), SuccessCriteria{});
  EXPECT_TRUE(s.success) << s.detail;
  EXPECT_NEAR(s.touchdown_error_m, 0.5, 1e-12);
  home.touchdown_p_W = Eigen::Vector3d(1.2, 0.9, 0);  // 1.5 m from the launch point
  const LandingScore far = ScoreLanding(home, Plane(0.0), SuccessCriteria{});
  EXPECT_EQ(far.reason, FailureReason::kOffTarget);
  EXPECT_NE(far.detail.find("launch point"), std::string::npos) << far.detail;
}

const LandingTarget kNoTarget;
constexpr PhysicsHealth kHealthy;

LandingTarget SiteAt(const Eigen::Vector3d& p_W) { return {TargetKind::kSite, p_W}; }

sim::VehicleTruth State(double t, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W) {
  sim::VehicleTruth truth;
  truth.t = t;
  truth.p_W = p_W;
  truth.v_W = v_W;
  return truth;
}

TEST(LandingMonitor, OnlyTouchdownsAfterTheLandingBeganCount) {
  const sim::VehicleOptions vehicle;
  const double kGear = vehicle.gear_height;
  SuccessCriteria criteria;
  criteria.settle_time_s = 2.0;
  const worlds::GroundTruth flat = Plane(0.0);
  LandingMonitor monitor(criteria, vehicle, flat);
  sim::ContactReport contacts;
  const LandingTarget site = SiteAt(Eigen::Vector3d(3, 0, 0));

  // a hop at takeoff: the contact monitor counts a touchdown before any landing signal
  contacts.touchdown_count = 1;
  monitor.Update(State(1.0, {0, 0, kGear}, {0, 0, -0.2}), contacts, false, false, kNoTarget,
                 kHealthy);
  EXPECT_FALSE(monitor.observation().touched_down);
  // the landing signal while airborne, then the touchdown on the site sinking at 0.4 m/s
  contacts.foot_in_contact.fill(false);
  monitor.Update(State(20.0, {3, 0, 5}, {0, 0, 0}), contacts, true, false, site, kHealthy);
  EXPECT_FALSE(monitor.observation().touched_down);
  contacts.touchdown_count = 2;
  contacts.foot_in_contact.fill(true);
  monitor.Update(State(30.0, {3.1, 0, kGear}, {0, 0.3, -0.4}), contacts, true, false, site,
                 kHealthy);
  const LandingObservation& o = monitor.observation();
  ASSERT_TRUE(o.touched_down);
  EXPECT_DOUBLE_EQ(o.touchdown_time, 30.0);
  EXPECT_NEAR(o.impact_speed, 0.4, 1e-12);
  EXPECT_NEAR((o.touchdown_p_W - Eigen::Vector3d(3.1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(o.touchdowns_after_landing, 1);
  // the motors stop at 31 s; the state is taken 2 s later, and then the monitor is done
  monitor.Update(State(31.0, {3.1, 0, kGear}, {0, 0, 0}), contacts, true, true, site, kHealthy);
  EXPECT_DOUBLE_EQ(o.motors_off_time, 31.0);
  monitor.Update(State(32.9, {3.1, 0, kGear}, {0, 0, 0}), contacts, true, true, site, kHealthy);
  EXPECT_FALSE(monitor.done());
  monitor.Update(State(33.0, {3.1, 0, kGear}, {0, 0, 0}), contacts, true, true, site, kHealthy);
  EXPECT_TRUE(monitor.done());
  EXPECT_TRUE(o.settled);
  EXPECT_EQ(o.target, TargetKind::kSite);
  EXPECT_EQ(o.target_W, site.p_W);
  EXPECT_TRUE(ScoreLanding(o, flat, criteria).success);
}

TEST(LandingMonitor, ALaterHarderContactAndALiftOffCount) {
  const sim::VehicleOptions vehicle;
  const double kGear = vehicle.gear_height;
  const worlds::GroundTruth flat = Plane(0.0);
  LandingMonitor monitor(SuccessCriteria{}, vehicle, flat);
  const LandingTarget site = SiteAt(Eigen::Vector3d(0, 0, 0));
  sim::ContactReport contacts;
  monitor.Update(State(10.0, {0, 0, 2}, {0, 0, -0.5}), contacts, true, false, site, kHealthy);
  // two feet touch at 0.3 m/s: the touchdown
  contacts.touchdown_count = 1;
  contacts.foot_in_contact = {true, false, true, false};
  monitor.Update(State(11.0, {0, 0, kGear}, {0, 0, -0.3}), contacts, true, false, site, kHealthy);
  EXPECT_NEAR(monitor.observation().impact_speed, 0.3, 1e-12);
  // the other two come down at 1.2 m/s: that impact is the one judged
  contacts.foot_in_contact = {true, true, true, true};
  monitor.Update(State(11.1, {0, 0, kGear}, {0, 0, -1.2}), contacts, true, false, site, kHealthy);
  EXPECT_NEAR(monitor.observation().impact_speed, 1.2, 1e-12);
  // it lifts off: every foot 8 cm above the ground
  contacts.foot_in_contact.fill(false);
  monitor.Update(State(11.3, {0, 0, kGear + 0.08}, {0, 0, 0}), contacts, true, false, site,
                 kHealthy);
  EXPECT_NEAR(monitor.observation().max_bounce, 0.08, 1e-6);
  contacts.touchdown_count = 2;
  contacts.foot_in_contact.fill(true);
  monitor.Update(State(11.5, {0, 0, kGear}, {0, 0, -0.4}), contacts, true, true, site, kHealthy);
  EXPECT_NEAR(monitor.observation().impact_speed, 1.2, 1e-12);
  EXPECT_EQ(monitor.observation().touchdowns_after_landing, 2);
}

TEST(LandingMonitor, AReturnToLaunchReplacesTheAbandonedSite) {
  const sim::VehicleOptions vehicle;
  const worlds::GroundTruth flat = Plane(0.0);
  LandingMonitor monitor(SuccessCriteria{}, vehicle, flat);
  sim::ContactReport contacts;
  monitor.Update(State(10.0, {4, 4, 5}, {0, 0, 0}), contacts, true, false,
                 SiteAt(Eigen::Vector3d(4, 4, 0)), kHealthy);
  EXPECT_EQ(monitor.observation().target, TargetKind::kSite);
  monitor.Update(State(20.0, {2, 2, 5}, {0, 0, 0}), contacts, true, false,
                 {TargetKind::kLaunch, Eigen::Vector3d::Zero()}, kHealthy);
  EXPECT_EQ(monitor.observation().target, TargetKind::kLaunch);
  EXPECT_EQ(monitor.observation().target_W, Eigen::Vector3d::Zero());
}

TEST(LandingMonitor, StandingOnTheGroundAtTheSignalIsNoTouchdown) {
  const sim::VehicleOptions vehicle;
  const worlds::GroundTruth flat = Plane(0.0);
  LandingMonitor monitor(SuccessCriteria{}, vehicle, flat);
  sim::ContactReport contacts;  // never airborne: no touchdown counted
  contacts.foot_in_contact.fill(true);
  const LandingTarget site = SiteAt(Eigen::Vector3d(0, 0, 0));
  monitor.Update(State(5.0, {0, 0, 0.25}, {0, 0, 0}), contacts, true, true, site, kHealthy);
  monitor.Update(State(9.0, {0, 0, 0.25}, {0, 0, 0}), contacts, true, true, site, kHealthy);
  EXPECT_FALSE(monitor.observation().touched_down);
  EXPECT_FALSE(monitor.done());
}

TEST(LandingMonitor, ACrashEndsTheWatch) {
  const sim::VehicleOptions vehicle;
  const worlds::GroundTruth flat = Plane(0.0);
  LandingMonitor monitor(SuccessCriteria{}, vehicle, flat);
  sim::ContactReport contacts;
  contacts.ever_crash_contact = true;
  contacts.first_crash_time = 12.5;
  contacts.first_crash_part = "arm1";
  monitor.Update(State(12.5, {0, 0, 3}, {0, 0, 0}), contacts, false, false, kNoTarget, kHealthy);
  EXPECT_TRUE(monitor.done());
  EXPECT_EQ(monitor.observation().crash_part, "arm1");
  EXPECT_EQ(ScoreLanding(monitor.observation(), Plane(0), SuccessCriteria{}).reason,
            FailureReason::kCrash);
}

}  // namespace
}  // namespace lander::run

namespace lander::run {
namespace {

// a 20 m x 20 m street at z = 0 with a flat 4 m x 2 m roof 1.5 m up, its footprint the known
// rectangle [2, 6] x [1, 3], as a structure of the ground truth
worlds::GroundTruth StreetWithARoof() {
  worlds::MapFrame frame;
  frame.x_min = -10.0;
  frame.y_max = 10.0;
  frame.cell = 0.05;
  frame.rows = frame.cols = 400;
  cv::Mat height(frame.rows, frame.cols, CV_32F, cv::Scalar(0.0f));
  for (int r = 0; r < frame.rows; ++r)
    for (int c = 0; c < frame.cols; ++c) {
      const Eigen::Vector2d p = frame.CellCentre(r, c);
      if (p.x() >= 2 && p.x() <= 6 && p.y() >= 1 && p.y() <= 3) height.at<float>(r, c) = 1.5f;
    }
  worlds::GroundTruth truth =
      worlds::GroundTruth::FromHeightMap(height, frame, worlds::GroundTruthOptions{});
  worlds::Structure roof;
  roof.id = 0;
  roof.kind = worlds::StructureKind::kBuilding;
  roof.footprint = {{2, 1}, {6, 1}, {6, 3}, {2, 3}};
  roof.top_height = 1.5;
  roof.ground_height = 0.0;
  worlds::MinimumEnclosingCircle(roof.footprint, &roof.centre, &roof.radius);
  truth.SetStructures({roof});
  return truth;
}

LandingObservation RestingAt(const Eigen::Vector3d& p) {
  LandingObservation o;
  o.target = TargetKind::kSite;
  o.target_W = p;
  o.touched_down = true;
  o.touchdown_time = 50.0;
  o.touchdown_p_W = p;
  o.impact_speed = 0.3;
  o.touchdowns_after_landing = 1;
  o.motors_off_time = 51.0;
  o.settled = true;
  o.settled_p_W = p;
  o.end_time = 53.0;
  return o;
}

TEST(OnTarget, TheRestPointMustBeInsideTheFootprintAndAboveTheStreet) {
  const worlds::GroundTruth truth = StreetWithARoof();
  SuccessCriteria criteria;
  criteria.on_target = true;
  // on the roof: inside the rectangle, 1.5 m above the street
  const LandingScore on = ScoreLanding(RestingAt({4.0, 2.0, 1.5}), truth, criteria, 0);
  EXPECT_TRUE(on.success) << on.detail;
  EXPECT_EQ(on.target_id, 0);
  EXPECT_TRUE(on.on_target);
  EXPECT_NEAR(on.height_above_ground_m, 1.5, 1e-12);
  // on the street beside it, inside the enclosing circle (radius sqrt(5) about (4, 2)) but
  // outside the rectangle: a sound landing off the structure
  const LandingScore street = ScoreLanding(RestingAt({4.0, -0.1, 0.0}), truth, criteria, 0);
  ASSERT_LT((Eigen::Vector2d(4.0, -0.1) - Eigen::Vector2d(4, 2)).norm(), std::sqrt(5.0));
  EXPECT_FALSE(street.success);
  EXPECT_EQ(street.reason, FailureReason::kOffStructure);
  EXPECT_FALSE(street.on_target);
  EXPECT_NE(street.detail.find("outside the footprint of structure 0"), std::string::npos)
      << street.detail;
  // inside the footprint but not high enough above the street (a ledge 0.3 m up)
  const LandingScore low = ScoreLanding(RestingAt({4.0, 2.0, 0.3}), StreetWithARoof(), criteria, 0);
  EXPECT_EQ(low.reason, FailureReason::kOffStructure);
  EXPECT_NEAR(low.height_above_ground_m, 0.3, 1e-12);
  EXPECT_NE(low.detail.find("0.30 m above the street"), std::string::npos) << low.detail;
  criteria.min_height_above_ground_m = 0.25;
  EXPECT_TRUE(ScoreLanding(RestingAt({4.0, 2.0, 0.3}), truth, criteria, 0).on_target);
  // without the criterion the same landing on the street succeeds, and still says where it was
  const LandingScore reported =
      ScoreLanding(RestingAt({4.0, -0.1, 0.0}), truth, SuccessCriteria{}, 0);
  EXPECT_TRUE(reported.success) << reported.detail;
  EXPECT_EQ(reported.target_id, 0);
  EXPECT_FALSE(reported.on_target);
}

// off_structure comes last: an unsafe rest or a landing far from its site is named for that
TEST(OnTarget, OffStructureIsTheLastReason) {
  const worlds::GroundTruth truth = StreetWithARoof();
  SuccessCriteria criteria;
  criteria.on_target = true;
  LandingObservation far = RestingAt({-5.0, -5.0, 0.0});
  far.target_W = Eigen::Vector3d(4, 2, 1.5);
  EXPECT_EQ(ScoreLanding(far, truth, criteria, 0).reason, FailureReason::kOffTarget);
  // on the roof's edge: the footprint straddles a 1.5 m drop, which the terrain tests name
  const FailureReason edge = ScoreLanding(RestingAt({6.0, 2.0, 1.5}), truth, criteria, 0).reason;
  EXPECT_TRUE(edge == FailureReason::kSlope || edge == FailureReason::kProtrusion ||
              edge == FailureReason::kRough)
      << ToString(edge);
  EXPECT_STREQ(ToString(FailureReason::kOffStructure), "off_structure");
  EXPECT_GT(static_cast<int>(FailureReason::kOffStructure),
            static_cast<int>(FailureReason::kOffTarget));
}

// with success.on_target the table ends in the structure's two criteria, and its first failure is
// still the grader's reason: on the roof, beside it, on a ledge too low, far from the site
TEST(OnTarget, TheCriteriaTableNamesTheStructuresCriteria) {
  const worlds::GroundTruth truth = StreetWithARoof();
  SuccessCriteria criteria;
  criteria.on_target = true;
  LandingObservation far = RestingAt({-5.0, -5.0, 0.0});
  far.target_W = Eigen::Vector3d(4, 2, 1.5);
  const std::vector<LandingObservation> cases = {
      RestingAt({4.0, 2.0, 1.5}), RestingAt({4.0, -0.1, 0.0}), RestingAt({4.0, 2.0, 0.3}), far};
  std::set<FailureReason> seen;
  for (const LandingObservation& o : cases) {
    const LandingScore score = ScoreLanding(o, truth, criteria, 0);
    const std::vector<Criterion> table = SuccessCriteriaTable(o, score, criteria);
    ASSERT_EQ(table.size(), 17u);
    EXPECT_EQ(FirstFailed(table), score.reason) << score.detail;
    seen.insert(score.reason);
  }
  EXPECT_EQ(seen, (std::set<FailureReason>{FailureReason::kNone, FailureReason::kOffStructure,
                                           FailureReason::kOffTarget}));

  // the low ledge: inside the footprint, 0.3 m against a floor of 0.5 m
  const LandingObservation low = RestingAt({4.0, 2.0, 0.3});
  const std::vector<Criterion> table =
      SuccessCriteriaTable(low, ScoreLanding(low, truth, criteria, 0), criteria);
  EXPECT_EQ(table[15].name, "on_structure");
  EXPECT_TRUE(table[15].passed);
  EXPECT_EQ(table[16].name, "height_above_ground");
  EXPECT_TRUE(table[16].at_least);
  EXPECT_NEAR(table[16].measured, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(table[16].threshold, 0.5);
  EXPECT_FALSE(table[16].passed);
  const nlohmann::ordered_json json = CriteriaJson(table);
  EXPECT_EQ(json[16]["comparison"], ">=");
  EXPECT_EQ(json[14]["comparison"], "<=");
  EXPECT_TRUE(json[15]["comparison"].is_null());
  EXPECT_EQ(json[16]["reason"], "off_structure");

  // without a designated structure neither is measured, and the run fails with off_structure
  const LandingObservation on_roof = RestingAt({4.0, 2.0, 1.5});
  const LandingScore none = ScoreLanding(on_roof, truth, criteria);
  EXPECT_EQ(none.reason, FailureReason::kOffStructure);
  const std::vector<Criterion> blind = SuccessCriteriaTable(on_roof, none, criteria);
  EXPECT_EQ(FirstFailed(blind), FailureReason::kOffStructure);
  EXPECT_TRUE(std::isnan(blind[15].measured));
  EXPECT_TRUE(std::isnan(blind[16].measured));
  EXPECT_TRUE(CriteriaJson(blind)[15]["measured"].is_null());
}

}  // namespace
}  // namespace lander::run
