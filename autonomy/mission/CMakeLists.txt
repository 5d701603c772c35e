# the mission state machine: take off, lawn-mower survey, the landing signals (planned, low
# battery, comms loss), site choice, planning, landing, return to launch. pure logic, no I/O
lander_add_module(mission
  SOURCES
    energy_model.cc
    leg_path.cc
    mission.cc
    mission_options.cc
    mission_types.cc
    site_selection.cc
  DEPS lander::core lander::msgs lander::control lander::perception lander::planning
       Eigen3::Eigen)
