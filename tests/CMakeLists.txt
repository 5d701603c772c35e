lander_add_test(sim_test LABEL sim
  SOURCES
    sim/flight_test.cc
    sim/fly_demo_test.cc
    sim/mixer_test.cc
    sim/rate_scheduler_test.cc
    sim/sensors_test.cc
    sim/vehicle_options_test.cc
    sim/wind_model_test.cc
  DEPS lander::sim)

add_test(NAME sim.cli_rejects_bad_options
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/cli_test.sh $<TARGET_FILE:lander>)
set_tests_properties(sim.cli_rejects_bad_options PROPERTIES LABELS sim)

add_subdirectory(bench)
