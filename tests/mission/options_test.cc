#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "autonomy/mission/mission.h"
#include "autonomy/mission/mission_options.h"
#include "autonomy/onboard/onboard.h"
#include "autonomy/onboard/onboard_options.h"

namespace lander {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(MissionOptions, DefaultsAreValid) {
  EXPECT_EQ(mission::MissionOptions{}.Validate(), "");
  EXPECT_EQ(mission::EnergyModelOptions{}.Validate(), "");
  EXPECT_DOUBLE_EQ(mission::MissionOptions{}.survey_speed, 0.5);  // the paper's
}

TEST(MissionOptions, EachBadFieldIsNamed) {
  auto error = [](auto change) {
    mission::MissionOptions o;
    change(o);
    return o.Validate();
  };
  EXPECT_EQ(error([](auto& o) { o.survey_speed = -1; }).rfind("survey_speed = -1", 0), 0u);
  EXPECT_EQ(error([](auto& o) { o.takeoff_altitude = 0; }).rfind("takeoff_altitude = 0", 0), 0u);
  EXPECT_EQ(error([](auto& o) { o.lane_spacing = kNaN; }).rfind("lane_spacing = nan", 0), 0u);
  EXPECT_EQ(error([](auto& o) { o.survey_max_W.y() = -20; }).rfind("survey_max_W[1] = -20", 0), 0u);
  EXPECT_EQ(
      error([](auto& o) { o.low_battery_threshold = 1.5; }).rfind("low_battery_threshold = 1.5", 0),
      0u);
  EXPECT_EQ(error([](auto& o) { o.comms_loss_timeout = 0; }).rfind("comms_loss_timeout", 0), 0u);
  EXPECT_EQ(
      error([](auto& o) { o.remote_station_W.z() = kNaN; }).rfind("remote_station_W[2] = nan", 0),
      0u);
  EXPECT_EQ(error([](auto& o) { o.max_site_attempts = 0; }).rfind("max_site_attempts = 0", 0), 0u);
  EXPECT_EQ(error([](auto& o) { o.failed_site_radius = -1.0; }).rfind("failed_site_radius = -1", 0),
            0u);
  EXPECT_EQ(error([](auto& o) { o.site_look_height = -1.0; }).rfind("site_look_height = -1", 0),
            0u);
  EXPECT_EQ(error([](auto& o) { o.site_look_dwell = kNaN; }).rfind("site_look_dwell = nan", 0), 0u);
  EXPECT_EQ(error([](auto& o) { o.edge_clearance = -1.0; }).rfind("edge_clearance = -1", 0), 0u);
  EXPECT_EQ(error([](auto& o) { o.edge_drop = 0.0; }).rfind("edge_drop = 0", 0), 0u);
  EXPECT_EQ(error([](auto& o) { o.edge_min_area = kNaN; }).rfind("edge_min_area = nan", 0), 0u);
  EXPECT_EQ(
      error([](auto& o) { o.energy.climb_efficiency = 2; }).rfind("energy.climb_efficiency = 2", 0),
      0u);
  EXPECT_EQ(error([](auto& o) { o.unhealthy_hover_time = -1; }).rfind("unhealthy_hover_time", 0),
            0u);
  // every site reachable is a valid choice
  EXPECT_EQ(
      error([](auto& o) { o.unhealthy_max_distance = std::numeric_limits<double>::infinity(); }),
      "");
}

TEST(MissionOptions, MissionRejectsInvalidOptionsAndAMissingPlanner) {
  mission::MissionOptions bad;
  bad.survey_speed = 0;
  auto plan = [](const msgs::StateEstimate&, const Eigen::Vector3d&) {
    return planning::LandingPlan{};
  };
  EXPECT_THROW(mission::Mission(bad, {plan}), std::invalid_argument);
  EXPECT_THROW(mission::Mission({}, {}), std::invalid_argument);
  EXPECT_NO_THROW(mission::Mission({}, {plan}));
  EXPECT_THROW(mission::Mission({}, {plan, -1.0}), std::invalid_argument);
}

TEST(OnboardOptions, DefaultsAreValid) { EXPECT_EQ(onboard::OnboardOptions{}.Validate(), ""); }

TEST(OnboardOptions, NestedErrorsCarryTheirPath) {
  onboard::OnboardOptions o;
  o.mission.survey_speed = -2;
  EXPECT_EQ(o.Validate().rfind("mission.survey_speed = -2", 0), 0u) << o.Validate();
  o = {};
  o.rates.detection_rate = -1;
  EXPECT_EQ(o.Validate().rfind("rates.detection_rate = -1", 0), 0u) << o.Validate();
  o = {};
  o.artifacts.frames_kept = 0;
  EXPECT_EQ(o.Validate().rfind("artifacts.frames_kept = 0", 0), 0u) << o.Validate();
  o = {};
  o.footprint_radius = 0;
  EXPECT_EQ(o.Validate().rfind("footprint_radius = 0", 0), 0u) << o.Validate();
  o = {};
  o.control.mass = -1;
  EXPECT_EQ(o.Validate().rfind("control.", 0), 0u) << o.Validate();
  o = {};
  o.planning.hover_height = -1;
  EXPECT_EQ(o.Validate().rfind("planning.", 0), 0u) << o.Validate();
  o = {};
  o.octomap.resolution = 0;
  EXPECT_EQ(o.Validate().rfind("octomap.", 0), 0u) << o.Validate();
  o = {};
  o.latency.detector = -0.1;
  EXPECT_EQ(o.Validate().rfind("latency.detector = -0.1", 0), 0u) << o.Validate();
  o = {};
  o.latency.planner = std::nan("");
  EXPECT_EQ(o.Validate().rfind("latency.planner = nan", 0), 0u) << o.Validate();
  o = {};
  o.latency.vo = 1.0;  // later than the estimator keeps its history for
  EXPECT_EQ(o.Validate().rfind("latency.vo = 1", 0), 0u) << o.Validate();
}

// a process in simulated time: busy for its latency after each input it takes, dropping those
// that come meanwhile. frames every 50 ms into a 170 ms detector: it takes one in four (the
// next free frame after 170 ms is the fourth), so three in four are dropped
TEST(DelayedProcess, DropsFramesThatComeWhileBusyAtThePredictedRate) {
  onboard::DelayedProcess detector(0.17);
  std::vector<double> delivered;
  const double period = 0.05;
  const int frames = 400;
  for (int i = 0; i < frames; ++i) {
    const double t = i * period;
    detector.DeliverDue(t);
    detector.Submit(t, [&delivered, t] { delivered.push_back(t); });
  }
  const int taken_every = static_cast<int>(std::ceil(0.17 / period));  // 4
  EXPECT_EQ(detector.taken(), frames / taken_every);
  EXPECT_EQ(detector.dropped(), frames - frames / taken_every);
  // each output came out a latency after its frame, and no sooner
  ASSERT_GE(delivered.size(), 2u);
  EXPECT_DOUBLE_EQ(delivered[1] - delivered[0], taken_every * period);
}

TEST(DelayedProcess, WithoutLatencyItDeliversInsideSubmit) {
  onboard::DelayedProcess mpc(0.0);
  int outputs = 0;
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(mpc.Submit(0.02 * i, [&outputs] { ++outputs; }));
  EXPECT_EQ(outputs, 10);
  EXPECT_EQ(mpc.dropped(), 0);
}

TEST(DelayedProcess, TheOutputArrivesALatencyAfterTheInput) {
  onboard::DelayedProcess planner(0.5);
  bool out = false;
  planner.Submit(10.0, [&out] { out = true; });
  EXPECT_FALSE(planner.DeliverDue(10.49));
  EXPECT_TRUE(planner.Busy(10.49));
  EXPECT_FALSE(out);
  EXPECT_TRUE(planner.DeliverDue(10.5));
  EXPECT_TRUE(out);
  EXPECT_FALSE(planner.Busy(10.5));
}

TEST(OnboardOptions, OnboardThrowsOnInvalidOptions) {
  onboard::OnboardOptions o;
  o.mission.lane_spacing = 0;
  EXPECT_THROW(onboard::Onboard{o}, std::invalid_argument);
}

}  // namespace
}  // namespace lander
