#pragma once

#include <cstdint>
#include <string>

#include "sim/camera_options.h"
#include "sim/flight_controller.h"
#include "sim/sensors/baro_model.h"
#include "sim/sensors/battery_model.h"
#include "sim/sensors/gps_model.h"
#include "sim/sensors/imu_model.h"
#include "sim/sensors/link_model.h"
#include "sim/sensors/mag_model.h"
#include "sim/sensors/wind_model.h"
#include "sim/vehicle_mjcf.h"
#include "sim/vehicle_options.h"

namespace lander::sim {

// everything that defines one simulated flight except the world.
struct SimOptions {
  uint64_t seed = 0;  // every random stream derives from it (RandomStream)
  // Hz, mujoco steps per second; the flight controller and its own imu (sim.imu's noise, the
  // stream "autopilot.imu") run with it
  double physics_rate = 500.0;
  double setpoint_rate = 50.0;  // Hz, how often the pilot is asked for a setpoint (<= 100)
  StartPose start;              // where the vehicle rests at t = 0
  // contacts the physics holds per step (mujoco's nconmax, 4 constraint rows each); more are
  // dropped and void the run (SimStatus::kBufferFull)
  int max_contacts = kDefaultMaxContacts;

  VehicleOptions vehicle;
  StereoCameraOptions camera;
  FlightControllerOptions flight_controller;
  ImuOptions imu;
  BaroOptions baro;
  GpsOptions gps;
  MagOptions mag;  // one compass on the vehicle: the autopilot and the on-board computer read it
  BatteryOptions battery;
  LinkOptions link;
  WindOptions wind;

  // "" when valid, else the first offending field with its path, e.g. "vehicle.mass = -1: ..."
  std::string Validate() const;
};

}  // namespace lander::sim
