#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
  EXPECT_THROW(mission::Mission(bad, Eigen::Vector3d::Zero(), {plan}), std::invalid_argument);
  EXPECT_THROW(mission::Mission({}, Eigen::Vector3d::Zero(), {}), std::invalid_argument);
  EXPECT_NO_THROW(mission::Mission({}, Eigen::Vector3d::Zero(), {plan}));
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
}

TEST(OnboardOptions, OnboardThrowsOnInvalidOptions) {
  onboard::OnboardOptions o;
  o.mission.lane_spacing = 0;
  EXPECT_THROW(onboard::Onboard(o, Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace lander
