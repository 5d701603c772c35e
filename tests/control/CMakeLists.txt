# the control laws on their own (axis model, flatness, mpc, controller, touchdown): fast
lander_add_test(control_test LABEL control
  SOURCES
    axis_model_test.cc
    controller_test.cc
    flatness_test.cc
    mpc_test.cc
    options_test.cc
    touchdown_test.cc
  DEPS lander::control)

# the controller flying the vehicle in mujoco (closed loop, landings; seconds of sim time each),
# apart so that ctest -L control stays fast: run the flights with ctest -L closed_loop. (ctest -L
# takes a regular expression, so a label containing "control" would run with -L control)
lander_add_test(control_sim_test LABEL closed_loop
  SOURCES
    closed_loop_test.cc
    landing_test.cc
  DEPS lander::control lander::planning lander::sim lander::test_support)

target_sources(lander_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/control_bench.cc)
target_link_libraries(lander_bench PRIVATE lander::control)
