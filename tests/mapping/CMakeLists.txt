# the maps on analytic scenes (tests/support/ray_caster.h: exact depth and colour of planes, boxes,
# spheres)
lander_add_test(mapping_test LABEL mapping
  SOURCES
    occupancy_map_test.cc
    surface_map_test.cc
    tsdf_map_test.cc
  DEPS lander::mapping lander::test_support assimp::assimp)

# the same maps from a survey of a rendered procedural world (links the simulator side: a test)
lander_add_test(mapping_survey_test LABEL mapping
  SOURCES
    survey_test.cc
  DEPS lander::mapping lander::test_support assimp::assimp)

target_sources(lander_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mapping_bench.cc)
target_link_libraries(lander_bench PRIVATE lander::mapping lander::test_support)
