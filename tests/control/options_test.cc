#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "autonomy/control/controller_options.h"
#include "autonomy/control/position_controller.h"
#include "autonomy/control/position_mpc.h"

namespace lander::control {
namespace {

TEST(ControlOptions, DefaultsAreValid) {
  EXPECT_EQ(ControllerOptions{}.Validate(), "");
  EXPECT_EQ(MpcOptions{}.Validate(), "");
  EXPECT_EQ(LandingOptions{}.Validate(), "");
  EXPECT_EQ(TouchdownOptions{}.Validate(), "");
  EXPECT_EQ(DisturbanceObserverOptions{}.Validate(), "");
  EXPECT_NO_THROW(PositionController{ControllerOptions{}});
}

TEST(ControlOptions, DefaultsMatchTheBrief) {
  const ControllerOptions o;
  EXPECT_EQ(o.mass, 2.4);
  EXPECT_GE(o.mpc.Horizon(), 1.0);  // s
  EXPECT_LE(o.mpc.Horizon(), 2.0);
  EXPECT_LE(o.landing.final_descent_speed, 0.5);  // m/s over the last metre
  EXPECT_EQ(o.landing.final_descent_height, 1.0);
}

// each case breaks one field; the message names it with its path
TEST(ControlOptions, ValidationNamesTheOffendingField) {
  const std::vector<std::pair<std::function<void(ControllerOptions&)>, std::string>> cases = {
      {[](ControllerOptions& o) { o.mass = 0.0; }, "mass = 0"},
      {[](ControllerOptions& o) { o.mpc.step = -0.05; }, "mpc.step = -0.05"},
      {[](ControllerOptions& o) { o.mpc.block_lengths = {}; }, "mpc.block_lengths"},
      {[](ControllerOptions& o) { o.mpc.block_lengths[2] = 0; }, "mpc.block_lengths[2] = 0"},
      {[](ControllerOptions& o) { o.mpc.time_constant.y() = -1.0; }, "mpc.time_constant[1] = -1"},
      {[](ControllerOptions& o) { o.mpc.position_weight.z() = NAN; }, "mpc.position_weight[2]"},
      {[](ControllerOptions& o) { o.mpc.acceleration_weight.x() = 0.0; },
       "mpc.acceleration_weight[0] = 0"},
      {[](ControllerOptions& o) { o.mpc.max_tilt = 2.0; }, "mpc.max_tilt = 2"},
      {[](ControllerOptions& o) { o.mpc.max_descent_acceleration = 10.0; },
       "mpc.max_descent_acceleration = 10"},
      {[](ControllerOptions& o) { o.mpc.max_horizontal_speed = 0.0; },
       "mpc.max_horizontal_speed = 0"},
      {[](ControllerOptions& o) { o.mpc.polygon_sides = 3; }, "mpc.polygon_sides = 3"},
      {[](ControllerOptions& o) { o.mpc.max_evaluations = 1; }, "mpc.max_evaluations = 1"},
      {[](ControllerOptions& o) { o.disturbance.time_constant = 0.0; },
       "disturbance.time_constant = 0"},
      {[](ControllerOptions& o) { o.landing.final_descent_height = -1.0; },
       "landing.final_descent_height = -1"},
      {[](ControllerOptions& o) { o.landing.final_descent_speed = 2.0; },
       "landing.final_descent_speed = 2: must be <= mpc.max_sink_speed"},
      {[](ControllerOptions& o) { o.landing.touchdown.confirm_time = -0.1; },
       "landing.touchdown.confirm_time = -0.1"},
      {[](ControllerOptions& o) { o.landing.touchdown.max_vertical_speed = INFINITY; },
       "landing.touchdown.max_vertical_speed = inf"},
  };
  for (const auto& [breaks, expected] : cases) {
    ControllerOptions o;
    breaks(o);
    const std::string error = o.Validate();
    EXPECT_EQ(error.rfind(expected, 0), 0u) << "got \"" << error << "\", wanted " << expected;
    try {
      PositionController controller(o);
      ADD_FAILURE() << "no exception for " << expected;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "ControllerOptions: " + error);
    }
  }
}

TEST(ControlOptions, MpcConstructorRejectsInvalidOptions) {
  MpcOptions o;
  o.tolerance = 0.0;
  EXPECT_THROW(PositionMpc{o}, std::invalid_argument);
}

}  // namespace
}  // namespace lander::control
