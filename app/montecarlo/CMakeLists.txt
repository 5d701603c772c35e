lander_add_module(montecarlo
  SOURCES
    baseline.cc
    batch.cc
    batch_options.cc
    batch_plan.cc
    check_options.cc
    check_report.cc
    checks.cc
    compare_batches.cc
    episode_pool.cc
    episode_record.cc
    gate.cc
    junit.cc
    plots.cc
    program_run.cc
    progress.cc
    report_html.cc
    results_log.cc
    shard_status.cc
    slurm_script.cc
    slurm_submit.cc
    statistics.cc
    submit_record.cc
    summary.cc
  DEPS lander::core lander::page lander::worlds nlohmann_json::nlohmann_json Eigen3::Eigen opencv_core
    opencv_imgproc opencv_imgcodecs tinyxml2::tinyxml2)
