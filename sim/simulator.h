#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>

#include "autonomy/msgs/attitude_thrust_setpoint.h"
#include "autonomy/msgs/baro_sample.h"
#include "autonomy/msgs/battery_status.h"
#include "autonomy/msgs/gps_fix.h"
#include "autonomy/msgs/imu_sample.h"
#include "autonomy/msgs/link_status.h"
#include "autonomy/msgs/mag_sample.h"
#include "sim/contact_monitor.h"
#include "sim/mujoco_model.h"
#include "sim/rate_scheduler.h"
#include "sim/sim_options.h"
#include "sim/world_mjcf.h"

namespace lander::sim {

// the true state of the vehicle; stays inside sim/ (scoring, tests, the demo pilot).
struct VehicleTruth {
  double t = 0.0;                                 // s
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m, body origin in W
  Eigen::Quaterniond q_W_B = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();      // m/s, body origin velocity in W
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();  // rad/s, angular rate in B
  RotorThrusts rotor_thrust{};                        // N, actual (lagged) thrust per rotor
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();   // m/s, air velocity at the vehicle
};

// the sensor messages that fell due in one physics step (each empty when not due).
struct StepEvents {
  std::optional<msgs::ImuSample> imu;
  std::optional<msgs::BaroSample> baro;
  std::optional<msgs::GpsFix> gps;
  std::optional<msgs::MagSample> mag;
  std::optional<msgs::BatteryStatus> battery;
  std::optional<msgs::LinkStatus> link;
  bool camera_due = false;    // a stereo frame should be rendered at this state
  bool setpoint_due = false;  // the pilot should send a new setpoint now
};

// the health of the physics so far. divergence outranks a full buffer: a step where both happen
// reports kDiverged, and contacts_dropped() still tells of the buffer
enum class SimStatus {
  kOk,
  kDiverged,    // mujoco met a non-finite state and reset it: the run is void
  kBufferFull,  // more contacts or constraints than <size> holds: contacts were dropped
};
const char* ToString(SimStatus status);

// how far the autopilot's attitude filter was from the true attitude, over every physics step
// since its pre-flight alignment (the simulator knows both; the autopilot only its own)
struct AttitudeErrorStats {
  double sum_squared = 0.0;  // rad^2
  double max = 0.0;          // rad
  int64_t samples = 0;
  double RmsDeg() const;  // NaN without samples
  double MaxDeg() const;
};

// the lockstep loop of one vehicle in one world. each Step() advances physics by one step:
// collision and kinematics at time t, the flight controller and external forces, then
// integration to t + dt; sensor messages due at t are returned. mujoco model and data are
// owned here; same options and seed give bit-identical runs.
class Simulator {
 public:
  // throws std::invalid_argument for invalid options, std::runtime_error for a bad world
  Simulator(const SimOptions& options, const WorldMjcf& world);

  StepEvents Step();

  // the flight controller holds it from the first step at or after setpoint.t on
  void SetSetpoint(const msgs::AttitudeThrustSetpoint& setpoint);
  // the setpoint the flight controller holds now
  const msgs::AttitudeThrustSetpoint& active_setpoint() const {
    return flight_controller_.setpoint();
  }
  const FlightController& flight_controller() const { return flight_controller_; }
  const AttitudeErrorStats& autopilot_attitude_error() const { return attitude_error_; }

  double time() const { return data_->time; }               // s
  double timestep() const { return model_->opt.timestep; }  // s
  int64_t step_count() const { return step_; }
  const SimOptions& options() const { return options_; }
  const VehicleTruth& truth() const { return truth_; }
  const ContactReport& contacts() const { return contacts_.report(); }
  const msgs::BatteryStatus battery() const { return battery_.Status(time()); }
  SimStatus status() const { return status_; }
  // contacts or constraints were dropped at some step (a full buffer); sticky
  bool contacts_dropped() const { return contacts_dropped_; }
  // the most contacts and constraint rows any step held, and what the buffers hold
  int peak_contacts() const { return peak_contacts_; }
  int peak_constraints() const { return peak_constraints_; }
  int contact_capacity() const { return model_->nconmax; }
  int constraint_capacity() const { return model_->njmax; }

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  // for the renderer: mjv_updateScene needs mutable data (it uses mujoco's scratch stack).
  // after Step(), positions in it are those of truth().t, the time sensors were sampled at
  mjData* mutable_data() { return data_.get(); }

 private:
  void ReadTruth();
  void ApplyAirForces();
  // the autopilot's calibration at rest before t = 0, at the start pose: its imu and the compass
  // sampled there for attitude_filter.preflight_time, their means align its filter
  void AlignAutopilot();

  SimOptions options_;
  ModelPtr model_;
  DataPtr data_;
  int vehicle_body_;
  int vehicle_qpos_;  // address of the free joint in qpos
  int vehicle_dof_;   // address of the free joint in qvel
  int accelerometer_adr_;
  int gyro_adr_;

  FlightController flight_controller_;
  ContactMonitor contacts_;
  ImuModel imu_;            // the on-board computer's
  ImuModel autopilot_imu_;  // the autopilot's own, sampled every physics step
  BaroModel baro_;
  GpsModel gps_;
  MagModel mag_;
  BatteryModel battery_;
  LinkModel link_;
  WindModel wind_;

  RateScheduler scheduler_;
  int imu_event_, baro_event_, gps_event_, mag_event_, battery_event_, link_event_, camera_event_,
      setpoint_event_;

  int64_t step_ = 0;
  VehicleTruth truth_;
  SimStatus status_ = SimStatus::kOk;
  bool contacts_dropped_ = false;
  int peak_contacts_ = 0;
  int peak_constraints_ = 0;
  AttitudeErrorStats attitude_error_;
};

}  // namespace lander::sim
