# position MPC producing attitude + thrust setpoints: the pure law (axis_model, position_mpc,
# flatness) and its stateful wrapper (position_controller)
lander_add_module(control
  SOURCES
    axis_model.cc
    control_status.cc
    controller_options.cc
    disturbance_observer.cc
    flatness.cc
    mpc_options.cc
    position_controller.cc
    position_mpc.cc
    touchdown_detector.cc
  DEPS lander::core lander::msgs Eigen3::Eigen NLopt::nlopt)
