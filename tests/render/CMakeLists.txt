# the analytic scenes the render tests and benchmarks look at
add_library(lander_render_test_scenes STATIC test_scene.cc textured_world.cc)
target_link_libraries(lander_render_test_scenes PUBLIC lander::render)
target_compile_options(lander_render_test_scenes PRIVATE ${LANDER_WARNINGS})

lander_add_test(render_test LABEL render
  SOURCES
    depth_buffer_test.cc
    depth_image_io_test.cc
    frustum_cull_test.cc
    image_noise_test.cc
    intrinsics_test.cc
    options_test.cc
    render_depth_test.cc
    renderer_context_test.cc
    stereo_depth_test.cc
    stereo_matcher_test.cc
    stereo_rig_test.cc
    subpixel_refiner_test.cc
  DEPS lander_render_test_scenes lander::worlds)

target_sources(lander_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/render_bench.cc)
target_link_libraries(lander_bench PRIVATE lander_render_test_scenes)
