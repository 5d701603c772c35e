# every perception test draws on the analytic depth maps of tests/support/ray_caster.h (ray
# intersection, no simulator)
lander_add_test(perception_test LABEL perception
  SOURCES
    evaluation_test.cc
    flatness_test.cc
    noisy_depth_test.cc
    options_test.cc
    paper_detector_test.cc
    px4_detector_test.cc
    site_evidence_test.cc
    site_map_test.cc
  DEPS lander::perception lander::test_support opencv_imgproc)

target_sources(lander_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/perception_bench.cc)
target_link_libraries(lander_bench PRIVATE lander::perception lander::test_support)

# `lander detect` on images this helper writes
add_executable(make_depth_image make_depth_image.cc)
target_link_libraries(make_depth_image PRIVATE lander::test_support opencv_imgcodecs)
target_compile_options(make_depth_image PRIVATE ${LANDER_WARNINGS})
add_test(NAME perception.detect_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/detect_cli_test.sh $<TARGET_FILE:lander> $<TARGET_FILE:make_depth_image>)
set_tests_properties(perception.detect_cli PROPERTIES LABELS perception)
