lander_add_test(worlds_test LABEL worlds
  SOURCES
    generator_test.cc
    ground_tiles_test.cc
    ground_truth_test.cc
    mesh_import_test.cc
    static_bodies_test.cc
    structure_test.cc
    vehicle_drop_test.cc
    world_spec_test.cc
  DEPS lander::worlds lander::sim)

# the debris_pile preset over 50 world seeds: prints the safe share of its heaps (ctest -R
# DebrisPile -V)
lander_add_test(debris_pile_test LABEL worlds
  SOURCES debris_pile_test.cc
  DEPS lander::worlds lander::sim)

target_sources(lander_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/worlds_bench.cc)
target_link_libraries(lander_bench PRIVATE lander::worlds)

add_test(NAME worlds.cli_world_command
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/world_cli_test.sh $<TARGET_FILE:lander>)
set_tests_properties(worlds.cli_world_command PROPERTIES LABELS worlds)
