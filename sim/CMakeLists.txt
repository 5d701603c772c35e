add_subdirectory(sensors)

# the simulation kernel: the vehicle in mujoco (model, motors, the autopilot), its sensors and
# faults, the lockstep simulator and the mjcf composition. nothing of the application
lander_add_module(sim
  SOURCES
    attitude_filter.cc
    camera_options.cc
    contact_monitor.cc
    flight_controller.cc
    mixer.cc
    mujoco_model.cc
    rotor_layout.cc
    sim_options.cc
    simulator.cc
    vehicle_mjcf.cc
    vehicle_options.cc
    world_mjcf.cc
  DEPS lander::core lander::msgs lander::sim_sensors mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json)
