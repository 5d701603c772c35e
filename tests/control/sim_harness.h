#pragma once

// closed-loop flights of the position controller in MuJoCo. the controller flies on ground
// truth turned into a StateEstimate here, in the test: autonomy/ never sees the simulator.
#include <Eigen/Geometry>
#include <cmath>

#include "autonomy/control/position_controller.h"
#include "autonomy/msgs/state_estimate.h"
#include "sim/simulator.h"

namespace lander::control::testing {

inline msgs::StateEstimate FromTruth(const sim::VehicleTruth& truth) {
  msgs::StateEstimate estimate;
  estimate.t = truth.t;
  estimate.p_W = truth.p_W;
  estimate.v_W = truth.v_W;
  estimate.q_W_B = truth.q_W_B;
  estimate.omega_B = truth.omega_B;
  return estimate;
}

inline ControllerOptions OptionsFor(const sim::SimOptions& sim_options) {
  ControllerOptions options;
  options.mass = sim_options.vehicle.mass;
  options.landing.gear_height = sim_options.vehicle.gear_height;
  return options;
}

// steps the simulator for `seconds`; at every setpoint tick the controller gets the truth as
// its estimate and its setpoint goes to the flight controller. observe(sim) runs after each
// step, tick(sim, setpoint) after each controller update. false if the physics diverged.
template <typename Observe, typename Tick>
bool Fly(sim::Simulator& sim, PositionController& controller, double seconds, Observe observe,
         Tick tick) {
  const int64_t steps = std::llround(seconds / sim.timestep());
  for (int64_t k = 0; k < steps; ++k) {
    const sim::StepEvents events = sim.Step();
    if (sim.status() != sim::SimStatus::kOk) return false;
    if (events.setpoint_due) {
      const msgs::AttitudeThrustSetpoint setpoint = controller.Update(FromTruth(sim.truth()));
      sim.SetSetpoint(setpoint);
      tick(sim, setpoint);
    }
    observe(sim);
  }
  return true;
}

inline bool Fly(sim::Simulator& sim, PositionController& controller, double seconds) {
  return Fly(
      sim, controller, seconds, [](const sim::Simulator&) {},
      [](const sim::Simulator&, const msgs::AttitudeThrustSetpoint&) {});
}

// rad, of z_B from z_W
inline double TiltOf(const Eigen::Quaterniond& q) {
  return std::acos(std::clamp((q.normalized() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
}

}  // namespace lander::control::testing
