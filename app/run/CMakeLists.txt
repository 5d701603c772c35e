# one scenario episode: the lockstep loop with the on-board stack, scoring from ground truth,
# result.json and the artifacts of `lander run`
lander_add_module(run
  SOURCES
    artifacts.cc
    costmap_images.cc
    episode.cc
    grader.cc
    landing_monitor.cc
    landing_score.cc
    result_json.cc
    run_output.cc
    world_source.cc
  DEPS lander::core lander::sim lander::worlds lander::render lander::scenario lander::scoring lander::onboard
       lander::perception Eigen3::Eigen nlohmann_json::nlohmann_json opencv_core opencv_imgproc
       opencv_imgcodecs)
