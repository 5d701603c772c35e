# the paper's landing-site detector, the PX4 safe-landing baseline, the global site list and its
# clustering. a pure library: never mujoco, GL, sim/, render/ or worlds/
lander_add_module(perception
  SOURCES
    cell_table.cc
    decision_map.cc
    dense_sites.cc
    depth_accuracy.cc
    energy.cc
    evaluation.cc
    flatness.cc
    frame.cc
    frame_input_check.cc
    paper_detector.cc
    paper_detector_options.cc
    presets.cc
    px4_detector.cc
    px4_detector_options.cc
    site_map.cc
    site_map_options.cc
    site_pipeline.cc
    stage_timer.cc
    steepness.cc
    surface_scale.cc
  DEPS lander::core lander::msgs Eigen3::Eigen opencv_core opencv_imgproc nanoflann::nanoflann)
