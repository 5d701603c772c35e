lander_add_test(mission_test LABEL mission
  SOURCES
    leg_path_test.cc
    mission_test.cc
    options_test.cc
    structure_mission_test.cc
  DEPS lander::mission lander::onboard)

# the on-board stack closed around the simulator (rendering, ground-truth depth)
lander_add_test(onboard_sim_test LABEL mission
  SOURCES onboard_sim_test.cc
  DEPS lander::onboard lander::sim lander::render lander::worlds)
