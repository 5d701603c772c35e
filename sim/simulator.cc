#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/validation.h"
#include "sim/vehicle_mjcf.h"

namespace lander::sim {
namespace {

int SensorAddress(const mjModel* m, const char* name) {
  return m->sensor_adr[RequireId(m, mjOBJ_SENSOR, name)];
}

// the autopilot's imu: the on-board imu's noise model, sampled at the physics rate
ImuOptions AutopilotImu(const SimOptions& options) {
  ImuOptions imu = options.imu;
  imu.rate = options.physics_rate;
  return imu;
}

constexpr double kRadToDeg = 180.0 / M_PI;

}  // namespace

double AttitudeErrorStats::RmsDeg() const {
  if (samples == 0) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(sum_squared / static_cast<double>(samples)) * kRadToDeg;
}

double AttitudeErrorStats::MaxDeg() const {
  if (samples == 0) return std::numeric_limits<double>::quiet_NaN();
  return max * kRadToDeg;
}

const char* ToString(SimStatus status) {
  switch (status) {
    case SimStatus::kOk:
      return "ok";
    case SimStatus::kDiverged:
      return "diverged";
    case SimStatus::kBufferFull:
      return "buffer full";
  }
  return "unknown";
}

Simulator::Simulator(const SimOptions& options, const WorldMjcf& world)
    : options_(ValidOrThrow(options, "SimOptions")),
      model_(LoadMjcf(BuildMjcf(world, options.vehicle, options.camera, options.start,
                                1.0 / options.physics_rate, options.max_contacts),
                      world.files, "simulation model")),
      data_(mj_makeData(model_.get())),
      vehicle_body_(RequireId(model_.get(), mjOBJ_BODY, mjcf_names::kVehicleBody)),
      vehicle_qpos_(model_->jnt_qposadr[model_->body_jntadr[vehicle_body_]]),
      vehicle_dof_(model_->jnt_dofadr[model_->body_jntadr[vehicle_body_]]),
      accelerometer_adr_(SensorAddress(model_.get(), mjcf_names::kAccelerometer)),
      gyro_adr_(SensorAddress(model_.get(), mjcf_names::kGyro)),
      flight_controller_(options.flight_controller, options.vehicle),
      contacts_(model_.get()),
      imu_(options.imu, options.seed),
      autopilot_imu_(AutopilotImu(options), options.seed, "autopilot.imu"),
      baro_(options.baro, options.seed),
      gps_(options.gps, options.seed),
      mag_(options.mag, options.seed),
      battery_(options.battery),
      link_(options.link),
      wind_(options.wind, options.seed),
      scheduler_(options.physics_rate) {
  imu_event_ = scheduler_.Add(options.imu.rate);
  baro_event_ = scheduler_.Add(options.baro.rate);
  gps_event_ = scheduler_.Add(options.gps.rate);
  mag_event_ = scheduler_.Add(options.mag.rate);
  battery_event_ = scheduler_.Add(options.battery.rate);
  link_event_ = scheduler_.Add(options.link.rate);
  camera_event_ = scheduler_.Add(options.camera.rate);
  setpoint_event_ = scheduler_.Add(options.setpoint_rate);
  mj_forward(model_.get(), data_.get());
  ReadTruth();
  AlignAutopilot();
}

void Simulator::AlignAutopilot() {
  const double rate = options_.physics_rate;
  const double duration = options_.flight_controller.attitude_filter.preflight_time;
  const int64_t samples = std::max<int64_t>(1, std::llround(duration * rate));
  // at rest the accelerometer reads +g along the world's up and the gyro nothing (the earth's
  // rate, 7e-5 rad/s, is below the gyro's noise)
  const Eigen::Vector3d f_B = truth_.q_W_B.inverse() * Eigen::Vector3d(0.0, 0.0, kGravity);
  Eigen::Vector3d f_sum = Eigen::Vector3d::Zero(), w_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d m_sum = Eigen::Vector3d::Zero();
  int m_count = 0;
  RateScheduler compass(rate);
  const int compass_event = compass.Add(options_.mag.rate);
  for (int64_t k = 0; k < samples; ++k) {
    const double t = -duration + static_cast<double>(k) / rate;
    const msgs::ImuSample imu = autopilot_imu_.Measure(t, f_B, Eigen::Vector3d::Zero());
    f_sum += imu.specific_force_B;
    w_sum += imu.angular_rate_B;
    if (compass.Due(compass_event, k)) {
      const msgs::MagSample mag = mag_.Measure(t, truth_.q_W_B);
      if (mag.valid) {
        m_sum += mag.field_B;
        ++m_count;
      }
    }
  }
  const double n = static_cast<double>(samples);
  const Eigen::Vector3d m_mean =
      m_count > 0 ? Eigen::Vector3d(m_sum / m_count) : Eigen::Vector3d::Zero();
  flight_controller_.filter().Align(0.0, f_sum / n, w_sum / n, m_mean);
}

void Simulator::SetSetpoint(const msgs::AttitudeThrustSetpoint& setpoint) {
  flight_controller_.SetSetpoint(setpoint);
}

void Simulator::ReadTruth() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const mjtNum* qpos = d->qpos + vehicle_qpos_;
  const mjtNum* qvel = d->qvel + vehicle_dof_;
  truth_.t = d->time;
  truth_.p_W = Eigen::Vector3d(qpos[0], qpos[1], qpos[2]);
  truth_.q_W_B = Eigen::Quaterniond(qpos[3], qpos[4], qpos[5], qpos[6]).normalized();
  // a free joint's linear velocity is in W, its angular velocity in the body frame
  truth_.v_W = Eigen::Vector3d(qvel[0], qvel[1], qvel[2]);
  truth_.omega_B = Eigen::Vector3d(qvel[3], qvel[4], qvel[5]);
  // mujoco 2.2 keeps the activations of stateful actuators last: actuator i has act[i - (nu - na)]
  for (int i = 0; i < kRotorCount; ++i) truth_.rotor_thrust[i] = d->act[i - (m->nu - m->na)];
  truth_.wind_W = wind_.velocity_W();
}

void Simulator::ApplyAirForces() {
  const VehicleOptions& v = options_.vehicle;
  const Eigen::Vector3d v_air = truth_.v_W - truth_.wind_W;
  const Eigen::Vector3d force_W = -(v.drag_linear + v.drag_quadratic * v_air.norm()) * v_air;
  // xfrc_applied acts at the body's centre of mass, which is the body origin here
  mjtNum* wrench = data_->xfrc_applied + 6 * vehicle_body_;
  for (int i = 0; i < 3; ++i) wrench[i] = force_W[i];
}

StepEvents Simulator::Step() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const double dt = m->opt.timestep;

  // positions and velocities at t: kinematics, collisions, velocity-stage sensors
  mj_step1(m, d);
  const double t = d->time;
  peak_contacts_ = std::max(peak_contacts_, d->ncon);
  peak_constraints_ = std::max(peak_constraints_, d->nefc);
  ReadTruth();
  contacts_.Update(d, t, truth_.v_W);
  ApplyAirForces();

  const bool battery_empty = battery_.Status(t).state_of_charge <= 0.0;
  // the autopilot acts on its imu sample of the previous step: one step of sensor latency
  const MixResult mix = flight_controller_.Update(t, dt);
  for (int i = 0; i < kRotorCount; ++i) d->ctrl[i] = battery_empty ? 0.0 : mix.thrusts[i];

  // accelerations at t (and the accelerometer), then integration to t + dt
  mj_step2(m, d);
  wind_.Step(dt);
  battery_.Integrate(dt, truth_.rotor_thrust);

  StepEvents events;
  const mjtNum* a = d->sensordata + accelerometer_adr_;
  const mjtNum* w = d->sensordata + gyro_adr_;
  const Eigen::Vector3d specific_force_B(a[0], a[1], a[2]), angular_rate_B(w[0], w[1], w[2]);
  flight_controller_.OnImu(autopilot_imu_.Measure(t, specific_force_B, angular_rate_B));
  if (scheduler_.Due(imu_event_, step_))
    events.imu = imu_.Measure(t, specific_force_B, angular_rate_B);
  // W's origin is on the ground at the launch point, so the true altitude is z
  if (scheduler_.Due(baro_event_, step_)) events.baro = baro_.Measure(t, truth_.p_W.z());
  if (scheduler_.Due(gps_event_, step_)) events.gps = gps_.Measure(t, truth_.p_W);
  if (scheduler_.Due(mag_event_, step_)) {
    events.mag = mag_.Measure(t, truth_.q_W_B);
    flight_controller_.OnMag(*events.mag);
  }
  if (flight_controller_.filter().aligned()) {
    const double error = flight_controller_.filter().q_W_B().angularDistance(truth_.q_W_B);
    attitude_error_.sum_squared += error * error;
    attitude_error_.max = std::max(attitude_error_.max, error);
    ++attitude_error_.samples;
  }
  if (scheduler_.Due(battery_event_, step_)) events.battery = battery_.Status(t);
  if (scheduler_.Due(link_event_, step_)) events.link = link_.Status(t);
  events.camera_due = scheduler_.Due(camera_event_, step_);
  events.setpoint_due = scheduler_.Due(setpoint_event_, step_);

  // a full contact or constraint buffer drops contacts: the vehicle could sink into the ground
  for (int w : {mjWARN_CONTACTFULL, mjWARN_CNSTRFULL}) {
    if (d->warning[w].number > 0) contacts_dropped_ = true;
  }
  if (contacts_dropped_ && status_ == SimStatus::kOk) status_ = SimStatus::kBufferFull;
  // the warning counts are cumulative, so once diverged the status stays so
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
    if (d->warning[w].number > 0) status_ = SimStatus::kDiverged;
  }
  ++step_;
  return events;
}

}  // namespace lander::sim
