#include "app/fly/demo_pilot.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/validation.h"

namespace lander::fly {

std::string DemoPilotOptions::Validate() const {
  if (!IsPositive(position_gain)) return FieldError("position_gain", position_gain, "must be > 0");
  if (!IsPositive(velocity_gain)) return FieldError("velocity_gain", velocity_gain, "must be > 0");
  if (!IsNonNegative(integral_gain)) {
    return FieldError("integral_gain", integral_gain, "must be >= 0");
  }
  if (!IsNonNegative(integral_limit)) {
    return FieldError("integral_limit", integral_limit, "must be >= 0");
  }
  if (!IsPositive(max_tilt) || max_tilt >= M_PI / 2) {
    return FieldError("max_tilt", max_tilt, "must be in (0, pi/2)");
  }
  if (!IsPositive(cruise_speed)) return FieldError("cruise_speed", cruise_speed, "must be > 0");
  if (!IsPositive(acceptance_radius)) {
    return FieldError("acceptance_radius", acceptance_radius, "must be > 0");
  }
  return "";
}

DemoPilot::DemoPilot(const DemoPilotOptions& options, double mass,
                     std::vector<Eigen::Vector3d> waypoints_W, double yaw)
    : options_(options),
      mass_(mass),
      yaw_(yaw),
      waypoints_(std::move(waypoints_W)),
      reached_at_(waypoints_.size(), std::numeric_limits<double>::quiet_NaN()) {
  ValidOrThrow(options, "DemoPilotOptions");
  if (waypoints_.empty()) throw std::invalid_argument("demo pilot: no waypoints");
}

msgs::AttitudeThrustSetpoint DemoPilot::Update(double dt, const sim::VehicleTruth& truth) {
  if (!has_reference_) {
    p_ref_W_ = truth.p_W;
    has_reference_ = true;
  }

  // move the reference point toward the target at cruise speed; once it sits on the target,
  // the target counts as reached when the vehicle is within the acceptance radius
  const Eigen::Vector3d& target = waypoints_[target_];
  const Eigen::Vector3d to_target = target - p_ref_W_;
  const double step = options_.cruise_speed * dt;
  Eigen::Vector3d v_ref_W = Eigen::Vector3d::Zero();
  if (to_target.norm() > step) {
    v_ref_W = to_target.normalized() * options_.cruise_speed;
    p_ref_W_ += v_ref_W * dt;
  } else {
    p_ref_W_ = target;
    if (std::isnan(reached_at_[target_]) &&
        (truth.p_W - target).norm() < options_.acceptance_radius) {
      reached_at_[target_] = truth.t;
      if (target_ + 1 < waypoints_.size()) ++target_;
    }
  }

  const Eigen::Vector3d position_error = p_ref_W_ - truth.p_W;
  integral_W_ += options_.integral_gain * position_error * dt;
  integral_W_ = integral_W_.cwiseMax(-options_.integral_limit).cwiseMin(options_.integral_limit);
  const Eigen::Vector3d a_W = options_.position_gain * position_error +
                              options_.velocity_gain * (v_ref_W - truth.v_W) + integral_W_;

  // differential flatness: the thrust vector is m (a + g z_W); bound its tilt
  Eigen::Vector3d force_W = mass_ * (a_W + sim::kGravity * Eigen::Vector3d::UnitZ());
  force_W.z() = std::max(force_W.z(), 0.1 * mass_ * sim::kGravity);
  const double max_horizontal = force_W.z() * std::tan(options_.max_tilt);
  const double horizontal = force_W.head<2>().norm();
  if (horizontal > max_horizontal) force_W.head<2>() *= max_horizontal / horizontal;

  const Eigen::Vector3d z_B = force_W.normalized();
  const Eigen::Vector3d x_heading(std::cos(yaw_), std::sin(yaw_), 0.0);
  const Eigen::Vector3d y_B = z_B.cross(x_heading).normalized();
  Eigen::Matrix3d R_W_B;
  R_W_B << y_B.cross(z_B), y_B, z_B;

  msgs::AttitudeThrustSetpoint setpoint;
  setpoint.t = truth.t;
  setpoint.mode = msgs::AttitudeThrustSetpoint::Mode::kAttitude;
  setpoint.q_W_B = Eigen::Quaterniond(R_W_B);
  // only the thrust along the present body axis acts as intended
  setpoint.thrust = std::max(force_W.dot(truth.q_W_B * Eigen::Vector3d::UnitZ()), 0.0);
  return setpoint;
}

}  // namespace lander::fly
