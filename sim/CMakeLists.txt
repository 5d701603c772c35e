add_subdirectory(sensors)
add_subdirectory(scoring)
add_subdirectory(scenario)
add_subdirectory(run)
add_subdirectory(montecarlo)

lander_add_module(sim
  SOURCES
    camera_options.cc
    contact_monitor.cc
    demo_pilot.cc
    flight_controller.cc
    fly_demo.cc
    mixer.cc
    mujoco_model.cc
    rotor_layout.cc
    sim_options.cc
    simulator.cc
    vehicle_mjcf.cc
    vehicle_options.cc
    world_mjcf.cc
  DEPS lander::core lander::msgs lander::sim_sensors mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json)

add_library(lander_sim_cli STATIC
  cli/detect_command.cc cli/fly_command.cc cli/mc_command.cc cli/run_command.cc cli/validate_command.cc cli/vector_option.cc
  cli/world_command.cc)
target_link_libraries(lander_sim_cli PUBLIC lander::sim CLI11::CLI11)
target_link_libraries(lander_sim_cli PRIVATE lander::perception lander::render lander::worlds opencv_imgcodecs
  opencv_imgproc)
target_compile_options(lander_sim_cli PRIVATE ${LANDER_WARNINGS})
target_link_libraries(lander_sim_cli PRIVATE lander::montecarlo lander::scenario lander::run)

add_executable(lander cli/lander_main.cc)
target_link_libraries(lander PRIVATE lander_sim_cli)
target_compile_options(lander PRIVATE ${LANDER_WARNINGS})
