#include "sim/sensors/imu_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/validation.h"

namespace lander::sim {
namespace {

// three draws in a fixed order (the order of constructor arguments is unspecified)
Eigen::Vector3d GaussianVector(RandomStream& random) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = random.Gaussian();
  return v;
}

}  // namespace

std::string ImuOptions::Validate() const {
  if (!IsPositive(rate)) return FieldError("rate", rate, "must be > 0");
  if (!IsNonNegative(accel_noise_density)) {
    return FieldError("accel_noise_density", accel_noise_density, "must be >= 0");
  }
  if (!IsNonNegative(accel_bias_random_walk)) {
    return FieldError("accel_bias_random_walk", accel_bias_random_walk, "must be >= 0");
  }
  if (!IsNonNegative(gyro_noise_density)) {
    return FieldError("gyro_noise_density", gyro_noise_density, "must be >= 0");
  }
  if (!IsNonNegative(gyro_bias_random_walk)) {
    return FieldError("gyro_bias_random_walk", gyro_bias_random_walk, "must be >= 0");
  }
  if (!IsNonNegative(accel_bias_initial_sigma)) {
    return FieldError("accel_bias_initial_sigma", accel_bias_initial_sigma, "must be >= 0");
  }
  if (!IsNonNegative(gyro_bias_initial_sigma)) {
    return FieldError("gyro_bias_initial_sigma", gyro_bias_initial_sigma, "must be >= 0");
  }
  return "";
}

ImuModel::ImuModel(const ImuOptions& options, uint64_t seed, std::string_view stream)
    : options_(options), random_(seed, stream) {
  ValidOrThrow(options_, "ImuOptions");
  accel_bias_ = options_.accel_bias_initial_sigma * GaussianVector(random_);
  gyro_bias_ = options_.gyro_bias_initial_sigma * GaussianVector(random_);
}

double ImuModel::AccelNoiseSigma() const {
  return options_.accel_noise_density * std::sqrt(options_.rate);
}

double ImuModel::GyroNoiseSigma() const {
  return options_.gyro_noise_density * std::sqrt(options_.rate);
}

msgs::ImuSample ImuModel::Measure(double t, const Eigen::Vector3d& specific_force_B,
                                  const Eigen::Vector3d& angular_rate_B) {
  if (last_t_) {
    // a repeated or out-of-order time stamp must not make sqrt(dt) NaN
    const double sqrt_dt = std::sqrt(std::max(0.0, t - *last_t_));
    accel_bias_ += options_.accel_bias_random_walk * sqrt_dt * GaussianVector(random_);
    gyro_bias_ += options_.gyro_bias_random_walk * sqrt_dt * GaussianVector(random_);
  }
  last_t_ = t;

  msgs::ImuSample sample;
  sample.t = t;
  sample.specific_force_B =
      specific_force_B + accel_bias_ + AccelNoiseSigma() * GaussianVector(random_);
  sample.angular_rate_B = angular_rate_B + gyro_bias_ + GyroNoiseSigma() * GaussianVector(random_);
  return sample;
}

}  // namespace lander::sim
