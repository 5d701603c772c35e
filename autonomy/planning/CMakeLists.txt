# OMPL as a target: its include list also names /usr/include, which as -isystem would break
# libstdc++'s #include_next, so only its own folder, as SYSTEM (keeps Boost's warnings out of
# -Werror). OMPL_LIBRARIES also lists unversioned Boost .so files that only Boost's -dev packages
# provide, and ODE; libompl.so records its own Boost dependencies, so it is linked alone.
list(GET OMPL_LIBRARIES 0 lander_ompl_library)
add_library(lander_ompl INTERFACE)
target_link_libraries(lander_ompl INTERFACE ${lander_ompl_library})
target_include_directories(lander_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})

# RRT* on the OctoMap, line-of-sight pruning, minimum-snap polynomials with NLopt time allocation
lander_add_module(planning
  SOURCES
    collision_checker.cc
    descent_start.cc
    feasibility.cc
    landing_planner.cc
    minimum_snap.cc
    occupancy_grid.cc
    path_pruning.cc
    polynomial_trajectory.cc
    rrt_star.cc
    time_allocation.cc
  DEPS lander::core lander::msgs Eigen3::Eigen octomap octomath NLopt::nlopt lander_ompl)
