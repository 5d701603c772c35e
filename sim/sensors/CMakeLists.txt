# sensor and environment models: functions of ground truth and a named random stream, no mujoco
lander_add_module(sim_sensors
  SOURCES
    baro_model.cc
    battery_model.cc
    gps_model.cc
    imu_model.cc
    link_model.cc
    mag_model.cc
    wind_model.cc
  DEPS lander::core lander::msgs Eigen3::Eigen)
