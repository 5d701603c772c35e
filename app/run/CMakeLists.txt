# one scenario episode: the lockstep loop with the on-board stack, scoring from ground truth,
# result.json, the artifacts and the episode page (report.html) of `lander run`
lander_add_module(run
  SOURCES
    artifacts.cc
    costmap_images.cc
    criteria.cc
    episode.cc
    grader.cc
    landing_monitor.cc
    landing_score.cc
    report/build_info.cc
    report/episode_page.cc
    report/episode_plots.cc
    report/frame_figures.cc
    result_json.cc
    run_output.cc
    world_source.cc
  DEPS lander::core lander::sim lander::worlds lander::render lander::scenario lander::scoring lander::onboard
       lander::perception lander::page Eigen3::Eigen nlohmann_json::nlohmann_json opencv_core
       opencv_imgproc opencv_imgcodecs)

# the versions on the episode page: the libraries found at configure time, the commit at every build
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(report/build_versions.h.in ${generated}/app/run/report/build_versions.h @ONLY)
add_custom_target(lander_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${generated}/app/run/report/git_commit.h -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${generated}/app/run/report/git_commit.h
  COMMENT "the commit for the episode page")
add_dependencies(lander_run lander_git_commit)
target_include_directories(lander_run PRIVATE ${generated})
