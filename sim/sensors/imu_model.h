#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "autonomy/msgs/imu_sample.h"
#include "core/random_stream.h"

namespace lander::sim {

// noise parameters in kalibr's (continuous-time) convention, as imu datasheets and calibration
// tools report them
struct ImuOptions {
  double rate = 200.0;                      // Hz, sample rate; scales the per-sample white noise
  double accel_noise_density = 2.0e-3;      // m/s^2/sqrt(Hz), accelerometer white noise
  double accel_bias_random_walk = 3.0e-4;   // m/s^3/sqrt(Hz), accelerometer bias drift
  double gyro_noise_density = 1.7e-4;       // rad/s/sqrt(Hz), gyro white noise
  double gyro_bias_random_walk = 2.0e-5;    // rad/s^2/sqrt(Hz), gyro bias drift
  double accel_bias_initial_sigma = 0.02;   // m/s^2, per-axis 1-sigma of the turn-on accel bias
  double gyro_bias_initial_sigma = 1.0e-3;  // rad/s, per-axis 1-sigma of the turn-on gyro bias

  // "" when valid, else the first offending field
  std::string Validate() const;
};

// a strapdown imu: truth + random-walk bias + white noise, per axis, on both triads.
class ImuModel {
 public:
  // throws std::invalid_argument if the options are invalid. `stream` names the random stream:
  // each physical imu on the vehicle has its own (the on-board computer's "imu", the
  // autopilot's "autopilot.imu"), so their noise and biases are independent
  ImuModel(const ImuOptions& options, uint64_t seed, std::string_view stream = "imu");

  // one sample at sim time t; the biases step by the time since the previous sample
  msgs::ImuSample Measure(double t, const Eigen::Vector3d& specific_force_B,
                          const Eigen::Vector3d& angular_rate_B);

  // per-sample white noise 1-sigma: density * sqrt(rate)
  double AccelNoiseSigma() const;  // m/s^2
  double GyroNoiseSigma() const;   // rad/s

  // the present biases, for tests and scoring (never for autonomy)
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }  // m/s^2
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }    // rad/s
  const ImuOptions& options() const { return options_; }

 private:
  ImuOptions options_;
  RandomStream random_;
  Eigen::Vector3d accel_bias_;
  Eigen::Vector3d gyro_bias_;
  std::optional<double> last_t_;  // s, time of the previous sample; none before the first
};

}  // namespace lander::sim
