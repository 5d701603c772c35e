# analytic scenes (exact depth and colour of planes, boxes, spheres) for the mapping tests
add_library(lander_mapping_test_scenes STATIC analytic_scene.cc)
target_link_libraries(lander_mapping_test_scenes PUBLIC lander::msgs Eigen3::Eigen opencv_core)
target_include_directories(lander_mapping_test_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(lander_mapping_test_scenes PRIVATE ${LANDER_WARNINGS})

lander_add_test(mapping_test LABEL mapping
  SOURCES
    occupancy_map_test.cc
    tsdf_map_test.cc
  DEPS lander::mapping lander_mapping_test_scenes assimp::assimp)

# the same maps from a survey of a rendered procedural world (links the simulator side: a test)
lander_add_test(mapping_survey_test LABEL mapping
  SOURCES
    survey_test.cc
  DEPS lander::mapping lander_render_test_scenes lander::worlds assimp::assimp)

target_sources(lander_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mapping_bench.cc)
target_link_libraries(lander_bench PRIVATE lander::mapping lander_render_test_scenes lander::worlds)
