# `lander fly`: the vehicle flown through waypoints by a pilot on ground truth, outside the
# mission (a demo of the simulator kernel, never part of the on-board stack)
lander_add_module(fly
  SOURCES
    demo_pilot.cc
    fly_demo.cc
  DEPS lander::core lander::msgs lander::sim Eigen3::Eigen nlohmann_json::nlohmann_json)
