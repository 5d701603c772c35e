# the on-board facade: one object that takes sensor messages in and gives setpoints and
# telemetry out (estimator, site pipeline, OctoMap, TSDF mesh, planner, controller, mission)
lander_add_module(onboard
  SOURCES
    delayed_process.cc
    onboard.cc
    onboard_options.cc
  DEPS lander::core lander::msgs lander::estimation lander::perception lander::mapping
       lander::planning lander::control lander::mission Eigen3::Eigen opencv_core)
