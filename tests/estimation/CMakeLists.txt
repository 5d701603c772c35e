lander_add_test(estimation_test LABEL estimation
  SOURCES
    eskf_test.cc
    row_match_test.cc
    state_estimator_test.cc
    stereo_vo_test.cc
  DEPS lander::estimation lander::sim_sensors)

target_sources(lander_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/estimation_bench.cc)
target_link_libraries(lander_bench PRIVATE lander::estimation)
