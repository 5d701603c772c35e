# scoring of the landing-site detectors against a world's ground truth: the truth as perception's
# SafetyGrid, the area the camera saw, precision and recall. shared by the scenario runner and
# Monte Carlo
lander_add_module(scoring
  SOURCES
    detection_score.cc
    safety_grid.cc
    seen_mask.cc
  DEPS lander::core lander::msgs lander::perception lander::worlds Eigen3::Eigen opencv_core
       opencv_imgproc)
