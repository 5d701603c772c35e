#include "sim/flight_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/validation.h"

namespace lander::sim {
std::string FlightControllerOptions::Validate() const {
  for (const std::string& error :
       {CheckEach("attitude_gain", attitude_gain, IsPositive, "must be > 0"),
        CheckEach("rate_gain", rate_gain, IsPositive, "must be > 0"),
        CheckEach("rate_integral_gain", rate_integral_gain, IsNonNegative, "must be >= 0"),
        CheckEach("max_rate", max_rate, IsPositive, "must be > 0")}) {
    if (!error.empty()) return error;
  }
  if (!IsNonNegative(rate_integral_limit)) {
    return FieldError("rate_integral_limit", rate_integral_limit, "must be >= 0");
  }
  return Nested("attitude_filter", attitude_filter.Validate());
}

FlightController::FlightController(const FlightControllerOptions& options,
                                   const VehicleOptions& vehicle)
    : options_(ValidOrThrow(options, "FlightControllerOptions")),
      inertia_(vehicle.inertia),
      mixer_(vehicle),
      filter_(options.attitude_filter) {}

void FlightController::SetSetpoint(const msgs::AttitudeThrustSetpoint& setpoint) {
  pending_.push_back(setpoint);
}

// tilt-prioritised quaternion attitude control (Brescianini, Hehn and D'Andrea 2013, as in PX4):
// first turn the thrust axis z_B onto the desired one by the shortest rotation, then add only a
// weighted share of the remaining yaw, so a large yaw error never tilts the vehicle.
Eigen::Vector3d FlightController::AttitudeLoop(const Eigen::Quaterniond& q_W_B,
                                               const Eigen::Quaterniond& q_W_B_desired) const {
  const Eigen::Quaterniond q = q_W_B.normalized();
  const Eigen::Quaterniond q_desired = q_W_B_desired.normalized();
  const Eigen::Vector3d z_B = q * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d z_B_desired = q_desired * Eigen::Vector3d::UnitZ();

  // reduced desired attitude: current attitude with only its thrust axis corrected
  Eigen::Quaterniond q_reduced = q_desired;
  if (z_B.dot(z_B_desired) > -1.0 + 1e-6) {  // antiparallel: no unique shortest rotation
    q_reduced = Eigen::Quaterniond::FromTwoVectors(z_B, z_B_desired) * q;
  }

  // the yaw still missing after the tilt correction, a rotation about the desired z_B
  Eigen::Quaterniond q_mix = q_reduced.inverse() * q_desired;
  if (q_mix.w() < 0.0) q_mix.coeffs() *= -1.0;
  const double yaw_weight =
      std::clamp(options_.attitude_gain.z() / options_.attitude_gain.x(), 0.0, 1.0);
  const double half_yaw = std::atan2(q_mix.z(), q_mix.w());
  const Eigen::Quaterniond q_yaw(std::cos(yaw_weight * half_yaw), 0.0, 0.0,
                                 std::sin(yaw_weight * half_yaw));
  const Eigen::Quaterniond q_target = q_reduced * q_yaw;

  Eigen::Quaterniond q_error = q.inverse() * q_target;
  if (q_error.w() < 0.0) q_error.coeffs() *= -1.0;
  // 2 vec(q_e) is the rotation vector for small errors; the yaw gain was folded into the weight
  Eigen::Vector3d gain = options_.attitude_gain;
  gain.z() = options_.attitude_gain.z() / std::max(yaw_weight, 1e-6);
  Eigen::Vector3d rate = 2.0 * q_error.vec().cwiseProduct(gain);
  return rate.cwiseMax(-options_.max_rate).cwiseMin(options_.max_rate);
}

MixResult FlightController::Update(double t, double dt) {
  while (!pending_.empty() && pending_.front().t <= t) {
    setpoint_ = pending_.front();
    pending_.pop_front();
  }
  using Mode = msgs::AttitudeThrustSetpoint::Mode;
  if (setpoint_.mode == Mode::kMotorsOff) {
    rate_integral_.setZero();
    last_mix_ = MixResult{};
    return last_mix_;
  }
  // without an attitude (never after the pre-flight alignment) hold the present one on the gyro
  Eigen::Vector3d rate_desired = Eigen::Vector3d::Zero();
  if (setpoint_.mode == Mode::kBodyRates) {
    rate_desired = setpoint_.body_rates_B;
  } else if (filter_.aligned()) {
    rate_desired = AttitudeLoop(filter_.q_W_B(), setpoint_.q_W_B);
  }
  return RateLoop(dt, rate_desired, filter_.rate_B(), setpoint_.thrust);
}

MixResult FlightController::RateLoop(double dt, const Eigen::Vector3d& rate_desired,
                                     const Eigen::Vector3d& omega_B, double thrust) {
  const Eigen::Vector3d rate_error = rate_desired - omega_B;

  // conditional integration (anti-windup): an axis the mixer could not serve last cycle
  // stops integrating until it can
  Eigen::Vector3d integrate = Eigen::Vector3d::Ones();
  if (last_mix_.roll_pitch_scale < 1.0) integrate.head<2>().setZero();
  if (last_mix_.yaw_scale < 1.0) integrate.z() = 0.0;
  const double limit = options_.rate_integral_limit;
  rate_integral_ +=
      options_.rate_integral_gain.cwiseProduct(rate_error).cwiseProduct(integrate) * dt;
  rate_integral_ = rate_integral_.cwiseMax(-limit).cwiseMin(limit);

  // euler's rotation equation: tau = I alpha + omega x I omega
  const Eigen::Vector3d angular_acceleration =
      options_.rate_gain.cwiseProduct(rate_error) + rate_integral_;
  const Eigen::Vector3d I_omega = inertia_.cwiseProduct(omega_B);
  const Eigen::Vector3d torque_B =
      inertia_.cwiseProduct(angular_acceleration) + omega_B.cross(I_omega);

  last_mix_ = mixer_.Mix(thrust, torque_B);
  return last_mix_;
}

}  // namespace lander::sim
