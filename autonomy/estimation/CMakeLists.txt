# state estimation: error-state EKF (IMU, GPS, baro, visual odometry) and stereo visual odometry
lander_add_module(estimation
  SOURCES
    eskf.cc
    eskf_options.cc
    row_match.cc
    state_estimator.cc
    stereo_vo.cc
  DEPS lander::core lander::msgs Eigen3::Eigen opencv_core opencv_imgproc opencv_features2d
       opencv_calib3d)
