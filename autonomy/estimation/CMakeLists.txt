#state estimation : error - state EKF(IMU, GPS, baro, visual odometry)
lander_add_module(
    estimation SOURCES eskf.cc eskf_options.cc DEPS lander::core lander::msgs Eigen3::Eigen)
