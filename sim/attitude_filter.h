#pragma once

#include <Eigen/Geometry>
#include <string>

#include "autonomy/msgs/imu_sample.h"
#include "autonomy/msgs/mag_sample.h"

namespace lander::sim {

// the autopilot's own attitude estimate: the explicit complementary filter of Mahony, Hamel and
// Pflimlin (2008, "Nonlinear complementary filters on the special orthogonal group", eq. 32),
// the filter of PX4's attitude_estimator_q and of most small autopilots. why this one and not an
// attitude EKF: the flight controller needs only an attitude that does not drift, at the IMU
// rate and in a few hundred nanoseconds; the gyro carries it, and two vector references pull it
// back slowly: the accelerometer's "up" for roll and pitch, the compass's "north" for the
// heading alone (projected onto z_W as PX4 does, so a disturbed field never tilts the vehicle).
// an integral term learns the gyro bias.
//
// the gains are low on purpose. a multirotor's accelerometer reads thrust, not gravity: while it
// accelerates, the specific force stays along z_B whatever the tilt (Leishman, Macdonald, Beard
// and McLain 2014, "Quadrotors and accelerometers"), and only its average over many seconds
// points up. so the accelerometer trims the gyro with a time constant of a minute, and the
// gyro bias is calibrated at rest before flight (as every autopilot does when it is powered up).
struct AttitudeFilterOptions {
  double accel_gain = 0.02;  // 1/s, rad/s of correction per rad of disagreement with "up"
  // 1/s^2, gyro-bias learning from it: damping 0.3, fast enough to follow the gyro bias's random
  // walk, slow enough that a manoeuvre's seconds of thrust-not-gravity are not learnt as a bias
  double accel_bias_gain = 1.0e-3;
  double mag_gain = 0.1;          // 1/s, of the heading towards the compass
  double mag_bias_gain = 2.5e-3;  // 1/s^2, z-gyro-bias learning from it (critically damped)
  // the accelerometer counts fully when its norm is g and not at all when it is off g by more
  // than this share of g (free fall, a hard manoeuvre, a touchdown)
  double accel_gate = 0.15;
  // s, the pre-flight calibration: this long at rest before t = 0, the mean accelerometer
  // levels the filter, the mean gyro is its initial bias, the mean compass its heading
  double preflight_time = 2.0;

  std::string Validate() const;
};

// what the filter believes, and how it came to
class AttitudeFilter {
 public:
  // throws std::invalid_argument on invalid options
  explicit AttitudeFilter(const AttitudeFilterOptions& options);

  // starts the filter from the means of a stationary calibration: specific force (m/s^2) and
  // gyro rate (rad/s) in B, and the compass field in B (uT; zero when the compass gave none)
  void Align(double t, const Eigen::Vector3d& mean_specific_force_B,
             const Eigen::Vector3d& mean_rate_B, const Eigen::Vector3d& mean_field_B);

  // integrates the gyro from the previous sample to this one and applies the corrections
  void Update(const msgs::ImuSample& imu);
  // corrects the heading towards a (valid) compass reading of the present time
  void OnMag(const msgs::MagSample& mag);

  bool aligned() const { return aligned_; }
  double time() const { return t_; }                               // s, of the last sample
  const Eigen::Quaterniond& q_W_B() const { return q_W_B_; }       // the estimate
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }  // rad/s
  // rad/s, the last gyro sample without its estimated bias: what the rate loop controls
  const Eigen::Vector3d& rate_B() const { return rate_B_; }

 private:
  // rad, the rotation (in B) that turns the estimate towards each reference
  Eigen::Vector3d AccelError(const Eigen::Vector3d& specific_force_B) const;
  Eigen::Vector3d MagError(const Eigen::Vector3d& field_B) const;

  AttitudeFilterOptions options_;
  bool aligned_ = false;
  double t_ = 0.0;
  Eigen::Quaterniond q_W_B_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_B_ = Eigen::Vector3d::Zero();
  bool heading_from_compass_ = false;  // the heading was ever set from the compass
  double last_mag_t_ = 0.0;            // s, of the last compass reading used
};

}  // namespace lander::sim
