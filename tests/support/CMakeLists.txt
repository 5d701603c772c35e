# the helpers the test folders share: analytic scenes ray-cast into depth and colour, camera poses,
# the detectors' analytic frames, the planning scenes as OctoMaps, the lawn-mower frames, the
# rendered survey of a world (posed or flown), and the files of a Monte Carlo batch (JUnit XML
# read back with tinyxml2 and checked with xmllint)
add_library(lander_test_support STATIC
  camera_poses.cc
  detector_frame.cc
  lawn_mower.cc
  mc_files.cc
  planning_scene.cc
  ray_caster.cc
  stereo_noise.cc
  survey.cc)
target_include_directories(lander_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lander_test_support
  PUBLIC lander::msgs lander::perception lander::render lander::sim lander::worlds
         lander_render_test_scenes octomap octomath opencv_core nlohmann_json::nlohmann_json
  PRIVATE lander::fly lander::mission lander::montecarlo GTest::gtest opencv_imgproc
          tinyxml2::tinyxml2)
target_compile_options(lander_test_support PRIVATE ${LANDER_WARNINGS})
add_library(lander::test_support ALIAS lander_test_support)
