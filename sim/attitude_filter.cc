#include "sim/attitude_filter.h"

#include <algorithm>
#include <cmath>

#include "core/validation.h"
#include "sim/vehicle_options.h"

namespace lander::sim {
namespace {

// the rotation by a rotation vector (rad); first order below a nanoradian
Eigen::Quaterniond Exp(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-9) {
    return Eigen::Quaterniond(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z()).normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

// the heading (rad, of x_B from east, CCW) that puts the horizontal part of a field measured
// in B, seen through the tilt q_tilt (heading zero), onto north (+y_W)
double HeadingOf(const Eigen::Quaterniond& q_tilt, const Eigen::Vector3d& field_B) {
  const Eigen::Vector3d m = q_tilt * field_B;
  // at heading psi, north appears in the heading-free frame at (sin psi, cos psi)
  return std::atan2(m.x(), m.y());
}

}  // namespace

std::string AttitudeFilterOptions::Validate() const {
  if (!IsNonNegative(accel_gain)) return FieldError("accel_gain", accel_gain, "must be >= 0");
  if (!IsNonNegative(accel_bias_gain)) {
    return FieldError("accel_bias_gain", accel_bias_gain, "must be >= 0");
  }
  if (!IsNonNegative(mag_gain)) return FieldError("mag_gain", mag_gain, "must be >= 0");
  if (!IsNonNegative(mag_bias_gain)) {
    return FieldError("mag_bias_gain", mag_bias_gain, "must be >= 0");
  }
  if (!IsPositive(accel_gate)) return FieldError("accel_gate", accel_gate, "must be > 0");
  if (!IsPositive(preflight_time)) {
    return FieldError("preflight_time", preflight_time, "must be > 0");
  }
  return "";
}

AttitudeFilter::AttitudeFilter(const AttitudeFilterOptions& options)
    : options_(ValidOrThrow(options, "AttitudeFilterOptions")) {}

void AttitudeFilter::Align(double t, const Eigen::Vector3d& mean_specific_force_B,
                           const Eigen::Vector3d& mean_rate_B,
                           const Eigen::Vector3d& mean_field_B) {
  // at rest the specific force is +g along the world's up, seen in B
  const Eigen::Quaterniond q_tilt = Eigen::Quaterniond::FromTwoVectors(
      mean_specific_force_B.normalized(), Eigen::Vector3d::UnitZ());
  heading_from_compass_ = mean_field_B.squaredNorm() > 0.0;
  last_mag_t_ = t;
  const double heading = heading_from_compass_ ? HeadingOf(q_tilt, mean_field_B) : 0.0;
  q_W_B_ = (Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) * q_tilt).normalized();
  gyro_bias_ = mean_rate_B;
  rate_B_.setZero();
  t_ = t;
  aligned_ = true;
}

void AttitudeFilter::OnMag(const msgs::MagSample& mag) {
  if (!mag.valid || !aligned_) return;
  if (!heading_from_compass_) {
    // aligned without a compass: the first reading sets the heading, the tilt stays
    const Eigen::Vector3d x_W = q_W_B_ * Eigen::Vector3d::UnitX();
    const Eigen::Quaterniond q_tilt =
        Eigen::Quaterniond(
            Eigen::AngleAxisd(-std::atan2(x_W.y(), x_W.x()), Eigen::Vector3d::UnitZ())) *
        q_W_B_;
    q_W_B_ = (Eigen::AngleAxisd(HeadingOf(q_tilt, mag.field_B), Eigen::Vector3d::UnitZ()) * q_tilt)
                 .normalized();
    heading_from_compass_ = true;
    last_mag_t_ = mag.t;
    return;
  }
  // the correction is applied when the reading comes, with the estimate of its time, over the
  // interval since the last one: between readings the gyro alone turns the heading (a held
  // reading would pull a turning estimate back by the turn since it was taken)
  const double dt = std::clamp(mag.t - last_mag_t_, 0.0, 1.0);
  last_mag_t_ = mag.t;
  if (dt <= 0.0) return;
  const Eigen::Vector3d e_mag = MagError(mag.field_B);
  gyro_bias_ -= options_.mag_bias_gain * e_mag * dt;
  q_W_B_ = (q_W_B_ * Exp(options_.mag_gain * e_mag * dt)).normalized();
}

Eigen::Vector3d AttitudeFilter::AccelError(const Eigen::Vector3d& f_B) const {
  const double norm = f_B.norm();
  const double weight =
      std::clamp(1.0 - std::abs(norm - kGravity) / (options_.accel_gate * kGravity), 0.0, 1.0);
  if (weight <= 0.0) return Eigen::Vector3d::Zero();
  // Mahony's v x v_hat: measured up against the estimate's up, both in B
  const Eigen::Vector3d up_estimated_B = q_W_B_.inverse() * Eigen::Vector3d::UnitZ();
  return weight * (f_B / norm).cross(up_estimated_B);
}

Eigen::Vector3d AttitudeFilter::MagError(const Eigen::Vector3d& field_B) const {
  // the field in W by the estimate: its horizontal part should point north (+y_W)
  const Eigen::Vector3d m_W = q_W_B_ * field_B;
  if (m_W.head<2>().squaredNorm() < 1e-12) return Eigen::Vector3d::Zero();
  const double heading_error = std::atan2(-m_W.x(), m_W.y());  // rad, estimate minus truth
  // turn back about z_W only (PX4 attitude_estimator_q), expressed in B
  return q_W_B_.inverse() * Eigen::Vector3d(0.0, 0.0, -heading_error);
}

void AttitudeFilter::Update(const msgs::ImuSample& imu) {
  if (!aligned_) return;
  const double dt = imu.t - t_;
  t_ = imu.t;
  rate_B_ = imu.angular_rate_B - gyro_bias_;
  if (dt <= 0.0) return;

  const Eigen::Vector3d e_accel = AccelError(imu.specific_force_B);
  // eq. 32: omega = gyro - bias + kP e, bias' = -kI e (the compass's share in OnMag)
  gyro_bias_ -= options_.accel_bias_gain * e_accel * dt;
  const Eigen::Vector3d omega = rate_B_ + options_.accel_gain * e_accel;
  q_W_B_ = (q_W_B_ * Exp(omega * dt)).normalized();
}

}  // namespace lander::sim
