#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

#include "autonomy/control/control_status.h"
#include "autonomy/control/controller_options.h"
#include "autonomy/control/disturbance_observer.h"
#include "autonomy/control/position_mpc.h"
#include "autonomy/control/touchdown_detector.h"
#include "autonomy/control/trajectory_sampler.h"
#include "autonomy/msgs/attitude_thrust_setpoint.h"
#include "autonomy/msgs/state_estimate.h"

namespace lander::control {

enum class ControlMode {
  kIdle,          // motors off, waiting for a command (the start)
  kHold,          // holding a position and heading
  kTrack,         // following a reference trajectory
  kLand,          // following the landing reference toward the site
  kFinalDescent,  // the last metre: straight down at the final descent speed until touchdown
  kLanded,        // touchdown detected, motors off
};

const char* ToString(ControlMode mode);

// what the last Update did.
struct ControllerSummary {
  ControlStatus status = ControlStatus::kOk;
  std::string message;  // why, when status is not kOk
  ControlMode mode = ControlMode::kIdle;
  MpcSummary mpc;                                           // of this cycle's solve (if any)
  Eigen::Vector3d command_W = Eigen::Vector3d::Zero();      // m/s^2, acceleration flown now
  Eigen::Vector3d disturbance_W = Eigen::Vector3d::Zero();  // m/s^2, observer estimate
  double tilt = 0.0;                                        // rad, of the attitude setpoint
  double touchdown_time = std::numeric_limits<double>::quiet_NaN();  // s, once landed
};

// the thin stateful wrapper around PositionMpc, run at the setpoint rate (50 Hz): it holds the
// mode and its reference, the warm start, the disturbance observer and the landing logic, and
// turns the MPC's acceleration into an attitude + thrust setpoint by differential flatness.
class PositionController {
 public:
  // throws std::invalid_argument when the options are invalid
  explicit PositionController(const ControllerOptions& options);

  // mode commands; they take effect at the next Update. from kIdle or kLanded they arm.
  void Hold(const Eigen::Vector3d& p_W, double yaw);  // m, rad
  void HoldCurrent();  // hold the position and heading of the next estimate
  void Track(TrajectorySampler reference);
  // follow `reference` (which must bring the feet below final_descent_height within
  // capture_radius of the site, as the planner's does) and land on site_W (m, the ground point
  // under the feet at touchdown)
  void Land(TrajectorySampler reference, const Eigen::Vector3d& site_W);
  void CutMotors();  // to kIdle at once

  // one control cycle on the state estimate: the setpoint for the flight controller
  msgs::AttitudeThrustSetpoint Update(const msgs::StateEstimate& estimate);

  ControlMode mode() const { return mode_; }
  const ControllerSummary& summary() const { return summary_; }
  const MpcPlan& plan() const { return plan_; }
  const ControllerOptions& options() const { return options_; }

 private:
  void Arm(ControlMode mode);
  void EnterFinalDescent(const msgs::StateEstimate& estimate);
  double FeetHeight(const Eigen::Vector3d& p_W) const;  // m, above the site
  double SinkBound(double feet_height) const;           // m/s, the landing envelope
  // m/s per prediction step: the envelope at the height the vehicle could have sunk to by then
  std::vector<double> SinkBounds(double feet_height) const;
  msgs::AttitudeThrustSetpoint MotorsOff(double t) const;

  ControllerOptions options_;
  PositionMpc mpc_;
  DisturbanceObserver observer_;
  TouchdownDetector touchdown_;

  ControlMode mode_ = ControlMode::kIdle;
  TrajectorySampler reference_;
  Eigen::Vector3d site_W_ = Eigen::Vector3d::Zero();
  bool hold_current_ = false;

  double last_t_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d last_command_W_ = Eigen::Vector3d::Zero();
  MpcPlan plan_;
  bool has_plan_ = false;
  ControllerSummary summary_;
};

}  // namespace lander::control
