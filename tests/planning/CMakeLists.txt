lander_add_test(planning_test LABEL planning
  SOURCES
    collision_checker_test.cc
    descent_surface_test.cc
    landing_planner_test.cc
    look_from_above_test.cc
    minimum_snap_test.cc
    options_test.cc
    path_pruning_test.cc
    polynomial_trajectory_test.cc
    rrt_star_test.cc
    time_allocation_test.cc
    walled_roof_test.cc
  DEPS lander::planning lander::mapping lander::test_support octomap octomath)

target_sources(lander_bench PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/planning_bench.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/polynomial_steer_rrt.cc)
# the polynomial-steer comparison uses OMPL directly (lander_ompl, see autonomy/planning)
target_link_libraries(lander_bench PRIVATE lander::planning lander::test_support lander_ompl octomap
                      octomath)
