#include "autonomy/estimation/eskf_options.h"

#include "core/validation.h"

namespace lander::estimation {

std::string EskfOptions::Validate() const {
  const std::pair<const char*, double> positive[] = {
      {"accel_noise_density", accel_noise_density},
      {"gyro_noise_density", gyro_noise_density},
      {"baro_noise_sigma", baro_noise_sigma},
      {"mag_heading_sigma", mag_heading_sigma},
      {"initial_position_sigma", initial_position_sigma},
      {"initial_velocity_sigma", initial_velocity_sigma},
      {"initial_tilt_sigma", initial_tilt_sigma},
      {"initial_yaw_sigma", initial_yaw_sigma},
      {"initial_accel_bias_sigma", initial_accel_bias_sigma},
      {"initial_gyro_bias_sigma", initial_gyro_bias_sigma},
      {"initial_baro_bias_sigma", initial_baro_bias_sigma},
      {"max_imu_gap", max_imu_gap},
      {"max_position_sigma", max_position_sigma}};
  for (const auto& [field, value] : positive) {
    if (!IsPositive(value)) return FieldError(field, value, "must be > 0");
  }
  const std::pair<const char*, double> non_negative[] = {
      {"accel_bias_random_walk", accel_bias_random_walk},
      {"gyro_bias_random_walk", gyro_bias_random_walk},
      {"baro_drift_random_walk", baro_drift_random_walk}};
  for (const auto& [field, value] : non_negative) {
    if (!IsNonNegative(value)) return FieldError(field, value, "must be >= 0");
  }
  if (!(gate_probability > 0.5 && gate_probability < 1.0)) {
    return FieldError("gate_probability", gate_probability, "must be in (0.5, 1)");
  }
  return "";
}

}  // namespace lander::estimation
