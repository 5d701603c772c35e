lander_add_module(montecarlo
  SOURCES
    batch.cc
    batch_options.cc
    batch_plan.cc
    episode_pool.cc
    episode_record.cc
    plots.cc
    progress.cc
    report_html.cc
    results_log.cc
    statistics.cc
    summary.cc
  DEPS lander::core lander::page lander::worlds nlohmann_json::nlohmann_json Eigen3::Eigen opencv_core opencv_imgproc
    opencv_imgcodecs)
