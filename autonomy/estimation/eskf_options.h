#pragma once

#include <string>

namespace lander::estimation {

// the error-state EKF's noise model and limits. imu densities follow the Kalibr convention
// (continuous-time white noise); defaults match the simulated IMU's defaults.
struct EskfOptions {
  double accel_noise_density = 2.0e-3;     // m/s^2/sqrt(Hz)
  double accel_bias_random_walk = 3.0e-4;  // m/s^3/sqrt(Hz)
  double gyro_noise_density = 1.7e-4;      // rad/s/sqrt(Hz)
  double gyro_bias_random_walk = 2.0e-5;   // rad/s^2/sqrt(Hz)
  double baro_noise_sigma = 0.10;          // m, white noise of one barometer reading
  double baro_drift_random_walk = 0.005;   // m/sqrt(s), the barometer's slow drift (a state)
  // rad, 1-sigma of one compass heading beyond the sensor's own noise: the compass's error is
  // not white (a declination or hard-iron offset of a few degrees, motor currents), so a reading
  // is trusted no more than this and GPS-aided motion can still pull the heading
  double mag_heading_sigma = 0.1;

  // 1-sigma of the initial state
  double initial_position_sigma = 1.0;     // m (the at-rest alignment sets it from its GPS mean)
  double initial_velocity_sigma = 0.1;     // m/s
  double initial_tilt_sigma = 0.02;        // rad, roll and pitch (levelled by the accelerometer)
  double initial_yaw_sigma = 0.07;         // rad, heading from the compass at rest (a few deg)
  double initial_accel_bias_sigma = 0.02;  // m/s^2, turn-on bias spread
  double initial_gyro_bias_sigma = 1e-3;   // rad/s, turn-on bias spread
  double initial_baro_bias_sigma = 0.05;   // m, the barometer is zeroed at launch

  // an update whose squared Mahalanobis distance exceeds the chi-square quantile of this
  // probability is rejected as an outlier (and counted), not fused
  double gate_probability = 0.999;
  // s, an IMU gap longer than this is not integrated across (the filter reports unhealthy)
  double max_imu_gap = 0.1;
  // m, the estimate is unhealthy once the largest position sigma grows past this
  double max_position_sigma = 5.0;

  std::string Validate() const;
};

}  // namespace lander::estimation
