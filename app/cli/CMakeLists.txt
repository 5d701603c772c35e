# the `lander` command: one subcommand per file, each a thin layer over the app modules
add_library(lander_cli STATIC
  detect_command.cc
  fly_command.cc
  mc_checks.cc
  mc_command.cc
  mc_slurm_command.cc
  run_command.cc
  validate_command.cc
  vector_option.cc
  world_command.cc)
target_link_libraries(lander_cli PUBLIC lander::sim CLI11::CLI11)
target_link_libraries(lander_cli PRIVATE lander::fly lander::montecarlo lander::page lander::perception
  lander::render lander::run lander::scenario lander::worlds opencv_imgcodecs opencv_imgproc)
target_compile_options(lander_cli PRIVATE ${LANDER_WARNINGS})

# the binary sits at build/bin/lander whatever the folder layout
add_executable(lander lander_main.cc)
target_link_libraries(lander PRIVATE lander_cli)
target_compile_options(lander PRIVATE ${LANDER_WARNINGS})
set_target_properties(lander PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
