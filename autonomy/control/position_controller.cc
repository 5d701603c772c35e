#include "autonomy/control/position_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "autonomy/control/flatness.h"
#include "core/validation.h"

namespace lander::control {
namespace {

bool IsFinite(const msgs::StateEstimate& e) {
  return std::isfinite(e.t) && e.p_W.allFinite() && e.v_W.allFinite() &&
         e.q_W_B.coeffs().allFinite() && e.q_W_B.norm() > 0.5;
}

}  // namespace

const char* ToString(ControlMode mode) {
  switch (mode) {
    case ControlMode::kIdle:
      return "idle";
    case ControlMode::kHold:
      return "hold";
    case ControlMode::kTrack:
      return "track";
    case ControlMode::kLand:
      return "land";
    case ControlMode::kFinalDescent:
      return "final descent";
    case ControlMode::kLanded:
      return "landed";
  }
  return "unknown";
}

PositionController::PositionController(const ControllerOptions& options)
    : options_(ValidOrThrow(options, "ControllerOptions")),
      mpc_(options.mpc),
      observer_(options.disturbance, options.mpc.time_constant),
      touchdown_(options.landing.touchdown) {}

void PositionController::Arm(ControlMode mode) {
  if (mode_ == ControlMode::kIdle || mode_ == ControlMode::kLanded) {
    observer_.Reset();
    last_command_W_.setZero();
    has_plan_ = false;
  }
  touchdown_.Reset();
  hold_current_ = false;
  mode_ = mode;
}

void PositionController::Hold(const Eigen::Vector3d& p_W, double yaw) {
  Arm(ControlMode::kHold);
  reference_ = HoldSampler(p_W, yaw);
}

void PositionController::HoldCurrent() {
  Arm(ControlMode::kHold);
  hold_current_ = true;
}

void PositionController::Track(TrajectorySampler reference) {
  Arm(ControlMode::kTrack);
  reference_ = std::move(reference);
}

void PositionController::Land(TrajectorySampler reference, const Eigen::Vector3d& site_W) {
  Arm(ControlMode::kLand);
  reference_ = std::move(reference);
  site_W_ = site_W;
}

void PositionController::CutMotors() {
  mode_ = ControlMode::kIdle;
  has_plan_ = false;
}

double PositionController::FeetHeight(const Eigen::Vector3d& p_W) const {
  return p_W.z() - options_.landing.gear_height - site_W_.z();
}

double PositionController::SinkBound(double feet_height) const {
  const LandingOptions& l = options_.landing;
  const double above = std::max(0.0, feet_height - l.final_descent_height);
  return std::sqrt(l.final_descent_speed * l.final_descent_speed +
                   2.0 * l.approach_deceleration * above);
}

std::vector<double> PositionController::SinkBounds(double feet_height) const {
  const double now = SinkBound(feet_height);
  std::vector<double> out(mpc_.steps());
  for (int k = 0; k < mpc_.steps(); ++k) {
    out[k] = SinkBound(feet_height - now * (k + 1) * options_.mpc.step);
  }
  return out;
}

msgs::AttitudeThrustSetpoint PositionController::MotorsOff(double t) const {
  msgs::AttitudeThrustSetpoint off;
  off.t = t;
  off.mode = msgs::AttitudeThrustSetpoint::Mode::kMotorsOff;
  return off;
}

void PositionController::EnterFinalDescent(const msgs::StateEstimate& estimate) {
  // straight down over the site from where the vehicle is, on through the ground, so the
  // vehicle keeps sinking at the final descent speed until it stands on the site
  const double t0 = estimate.t;
  const double z0 = estimate.p_W.z();
  const double speed = options_.landing.final_descent_speed;
  const Eigen::Vector2d xy = site_W_.head<2>();
  const double yaw = reference_ ? reference_(t0).yaw : Yaw(estimate.q_W_B);
  reference_ = [=](double t) {
    msgs::TrajectorySample s;
    s.t = t;
    s.p_W << xy, z0 - speed * std::max(0.0, t - t0);
    s.v_W.z() = t >= t0 ? -speed : 0.0;
    s.yaw = std::isfinite(yaw) ? yaw : 0.0;
    return s;
  };
  mode_ = ControlMode::kFinalDescent;
  touchdown_.Reset();
}

msgs::AttitudeThrustSetpoint PositionController::Update(const msgs::StateEstimate& estimate) {
  const MpcOptions& o = options_.mpc;
  summary_ = ControllerSummary{};
  summary_.mode = mode_;
  if (!IsFinite(estimate)) {
    summary_.status = ControlStatus::kInvalidInput;
    summary_.message = "non-finite state estimate";
    if (mode_ == ControlMode::kIdle || mode_ == ControlMode::kLanded) return MotorsOff(estimate.t);
    // blind: level attitude at the last heading with the thrust that held the last command
    const AttitudeThrust level = AccelerationToAttitude(Eigen::Vector3d::Zero(), plan_.yaw,
                                                        options_.mass, o.gravity, o.max_tilt);
    msgs::AttitudeThrustSetpoint setpoint;
    setpoint.t = estimate.t;
    setpoint.mode = msgs::AttitudeThrustSetpoint::Mode::kAttitude;
    setpoint.q_W_B = level.q_W_B;
    setpoint.thrust = options_.mass * (o.gravity + last_command_W_.z());
    return setpoint;
  }

  const double dt = std::isfinite(last_t_) ? estimate.t - last_t_ : 0.0;
  last_t_ = estimate.t;
  if (mode_ == ControlMode::kIdle || mode_ == ControlMode::kLanded) {
    summary_.touchdown_time = touchdown_.touchdown_time();
    return MotorsOff(estimate.t);
  }
  const Eigen::Vector3d unexplained = observer_.Update(dt, estimate.v_W, last_command_W_);
  summary_.disturbance_W = observer_.disturbance_W();

  if (hold_current_) {
    reference_ = HoldSampler(estimate.p_W, Yaw(estimate.q_W_B));
    hold_current_ = false;
  }
  const double feet_height = FeetHeight(estimate.p_W);
  if (mode_ == ControlMode::kLand && feet_height <= options_.landing.final_descent_height &&
      (estimate.p_W.head<2>() - site_W_.head<2>()).norm() <= options_.landing.capture_radius) {
    EnterFinalDescent(estimate);
  }
  if (mode_ == ControlMode::kFinalDescent &&
      touchdown_.Update(estimate.t, unexplained.z(), estimate.v_W.z(), feet_height)) {
    mode_ = ControlMode::kLanded;
    has_plan_ = false;
    summary_.mode = mode_;
    summary_.touchdown_time = touchdown_.touchdown_time();
    return MotorsOff(estimate.t);
  }
  summary_.mode = mode_;

  MpcProblem problem;
  problem.t = estimate.t;
  problem.p_W = estimate.p_W;
  problem.v_W = estimate.v_W;
  problem.a_W = observer_.achieved_W();
  problem.disturbance_W = observer_.disturbance_W();
  problem.previous_command_W = last_command_W_;
  if (mode_ == ControlMode::kLand) problem.max_sink_speed = SinkBounds(feet_height);
  if (mode_ == ControlMode::kFinalDescent) {
    problem.max_sink_speed.assign(mpc_.steps(), options_.landing.final_descent_speed);
  }
  if (has_plan_) problem.warm_start = mpc_.Shift(plan_, dt);
  summary_.mpc = mpc_.Solve(problem, reference_, &plan_);
  has_plan_ = true;
  summary_.status = summary_.mpc.status;
  summary_.message = summary_.mpc.message;
  if (summary_.status == ControlStatus::kOk && !estimate.healthy) {
    summary_.status = ControlStatus::kEstimateUnhealthy;
    summary_.message = "the estimator reports itself unhealthy";
  }

  // flatness; the clamp makes the tilt limit exact whatever the solver returned
  const AttitudeThrust attitude = AccelerationToAttitude(plan_.commands_W.front(), plan_.yaw,
                                                         options_.mass, o.gravity, o.max_tilt);
  last_command_W_ = attitude.force_W / options_.mass - o.gravity * Eigen::Vector3d::UnitZ();
  summary_.command_W = last_command_W_;
  summary_.tilt = attitude.tilt;

  msgs::AttitudeThrustSetpoint setpoint;
  setpoint.t = estimate.t;
  setpoint.mode = msgs::AttitudeThrustSetpoint::Mode::kAttitude;
  setpoint.q_W_B = attitude.q_W_B;
  // only the thrust along the present body axis acts as planned
  const Eigen::Vector3d z_B = estimate.q_W_B.normalized() * Eigen::Vector3d::UnitZ();
  setpoint.thrust = std::max(attitude.force_W.dot(z_B), 0.0);
  return setpoint;
}

}  // namespace lander::control
