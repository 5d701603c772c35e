#include <gtest/gtest.h>

#include <cmath>

#include "autonomy/planning/landing_planner.h"

namespace lander::planning {
namespace {

TEST(PlanningOptions, DefaultsAreValid) {
  EXPECT_EQ(CollisionOptions{}.Validate(), "");
  EXPECT_EQ(RrtStarOptions{}.Validate(), "");
  EXPECT_EQ(TimeAllocationOptions{}.Validate(), "");
  EXPECT_EQ(FeasibilityOptions{}.Validate(), "");
  EXPECT_EQ(YawOptions{}.Validate(), "");
  EXPECT_EQ(LandingPlannerOptions{}.Validate(), "");
}

// each broken field is named, with the path of the member it sits in
TEST(PlanningOptions, ErrorsNameTheField) {
  auto error = [](auto mutate) {
    LandingPlannerOptions options;
    mutate(options);
    return options.Validate();
  };
  using O = LandingPlannerOptions;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {error([](O& o) { o.hover_height = 0.0; }), "hover_height"},
      {error([](O& o) { o.touchdown_height = 3.0; }), "touchdown_height"},
      {error([](O& o) { o.descent_speed = std::nan(""); }), "descent_speed"},
      {error([](O& o) { o.descent_speed = 9.0; }), "descent_speed"},
      {error([](O& o) { o.bounds_margin_up = -1.0; }), "bounds_margin_up"},
      {error([](O& o) { o.max_collision_repairs = -1; }), "max_collision_repairs"},
      {error([](O& o) { o.collision.vehicle_radius = 0.0; }), "collision.vehicle_radius"},
      {error([](O& o) { o.collision.motion_resolution = 1.0; }), "collision.motion_resolution"},
      {error([](O& o) { o.rrt.seed = 0; }), "rrt.seed"},
      {error([](O& o) { o.rrt.cost_threshold_factor = 0.5; }), "rrt.cost_threshold_factor"},
      {error([](O& o) { o.rrt.goal_bias = 1.5; }), "rrt.goal_bias"},
      {error([](O& o) { o.time_allocation.time_penalty = 0.0; }), "time_allocation.time_penalty"},
      {error([](O& o) { o.time_allocation.max_segment_time = 0.05; }),
       "time_allocation.max_segment_time"},
      {error([](O& o) { o.feasibility.max_tilt = 2.0; }), "feasibility.max_tilt"},
      {error([](O& o) { o.feasibility.max_thrust = 20.0; }), "feasibility.max_thrust"},
      {error([](O& o) { o.feasibility.stretch_step = 1.0; }), "feasibility.stretch_step"},
      {error([](O& o) { o.yaw.max_yaw_rate = std::nan(""); }), "yaw.max_yaw_rate"},
  };
  for (const auto& [message, field] : cases) {
    EXPECT_EQ(message.rfind(field + " = ", 0), 0u) << "expected " << field << ", got " << message;
  }
}

}  // namespace
}  // namespace lander::planning
