#include "sim/simulator.h"

#include <algorithm>
#include <stdexcept>

#include "core/validation.h"
#include "sim/vehicle_mjcf.h"

namespace lander::sim {
namespace {

int SensorAddress(const mjModel* m, const char* name) {
  return m->sensor_adr[RequireId(m, mjOBJ_SENSOR, name)];
}

}  // namespace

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
      baro_(options.baro, options.seed),
      gps_(options.gps, options.seed),
      battery_(options.battery),
      link_(options.link),
      wind_(options.wind, options.seed),
      scheduler_(options.physics_rate) {
  imu_event_ = scheduler_.Add(options.imu.rate);
  baro_event_ = scheduler_.Add(options.baro.rate);
  gps_event_ = scheduler_.Add(options.gps.rate);
  battery_event_ = scheduler_.Add(options.battery.rate);
  link_event_ = scheduler_.Add(options.link.rate);
  camera_event_ = scheduler_.Add(options.camera.rate);
  setpoint_event_ = scheduler_.Add(options.setpoint_rate);
  mj_forward(model_.get(), data_.get());
  ReadTruth();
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
  const MixResult mix = flight_controller_.Update(dt, truth_.q_W_B, truth_.omega_B);
  for (int i = 0; i < kRotorCount; ++i) d->ctrl[i] = battery_empty ? 0.0 : mix.thrusts[i];

  // accelerations at t (and the accelerometer), then integration to t + dt
  mj_step2(m, d);
  wind_.Step(dt);
  battery_.Integrate(dt, truth_.rotor_thrust);

  StepEvents events;
  if (scheduler_.Due(imu_event_, step_)) {
    const mjtNum* a = d->sensordata + accelerometer_adr_;
    const mjtNum* w = d->sensordata + gyro_adr_;
    events.imu =
        imu_.Measure(t, Eigen::Vector3d(a[0], a[1], a[2]), Eigen::Vector3d(w[0], w[1], w[2]));
  }
  // W's origin is on the ground at the launch point, so the true altitude is z
  if (scheduler_.Due(baro_event_, step_)) events.baro = baro_.Measure(t, truth_.p_W.z());
  if (scheduler_.Due(gps_event_, step_)) events.gps = gps_.Measure(t, truth_.p_W);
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
