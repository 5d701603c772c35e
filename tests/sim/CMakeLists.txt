lander_add_test(sim_test LABEL sim
  SOURCES
    attitude_filter_test.cc
    flight_test.cc
    mixer_test.cc
    rate_scheduler_test.cc
    sensors_test.cc
    vehicle_options_test.cc
    wind_model_test.cc
  DEPS lander::sim lander::fly)

add_test(NAME sim.cli_rejects_bad_options
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:lander>)
set_tests_properties(sim.cli_rejects_bad_options PROPERTIES LABELS sim)

target_sources(lander_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sim_bench.cc)
target_link_libraries(lander_bench PRIVATE lander::sim lander::fly)
