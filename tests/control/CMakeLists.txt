lander_add_test(control_test LABEL control
  SOURCES
    axis_model_test.cc
    closed_loop_test.cc
    controller_test.cc
    flatness_test.cc
    landing_test.cc
    mpc_test.cc
    options_test.cc
    touchdown_test.cc
    ${PROJECT_SOURCE_DIR}/tests/planning/scene.cc
  DEPS lander::control lander::planning lander::sim)

target_sources(lander_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/control_bench.cc)
target_link_libraries(lander_bench PRIVATE lander::control)
