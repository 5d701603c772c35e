#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "autonomy/msgs/battery_status.h"

namespace lander::sim {

// defaults: a dji tb47d pack on a 2.4 kg quad with 13-inch props
struct BatteryOptions {
  double rate = 10.0;                    // Hz, fuel gauge report rate
  double capacity = 99.9;                // Wh, usable energy of a full pack
  double initial_state_of_charge = 1.0;  // 0..1, charge at the start of the run, by energy
  int cells = 6;                         // cells in series
  double cell_voltage_full = 4.2;        // V, open-circuit cell voltage when full
  double cell_voltage_empty = 3.3;       // V, open-circuit cell voltage when empty
  double internal_resistance = 0.05;     // ohm, whole pack, series
  double rotor_radius = 0.165;           // m, propeller radius
  double air_density = 1.225;            // kg/m^3, sea-level standard atmosphere
  double propulsion_efficiency = 0.6;    // (0..1], figure of merit * motor * esc
  double avionics_power = 20.0;          // W, constant draw of everything but the rotors

  // "" when valid, else the first offending field
  std::string Validate() const;
};

// energy bookkeeping from rotor thrusts by ideal momentum theory, with a linear open-circuit
// voltage curve and a series internal resistance. deterministic: no randomness.
class BatteryModel {
 public:
  // throws std::invalid_argument if the options are invalid
  explicit BatteryModel(const BatteryOptions& options);

  // draw the power of these per-rotor thrusts (N) for dt seconds; negative thrust counts as zero
  void Integrate(double dt, const std::array<double, 4>& rotor_thrusts_N);

  // the fuel gauge at sim time t, under the load of the last Integrate() (none before it)
  msgs::BatteryStatus Status(double t) const;

  double energy_used_wh() const { return energy_used_wh_; }  // Wh, drawn since the start
  const BatteryOptions& options() const { return options_; }

  // electrical power (W) one rotor draws for thrust_N: T^(3/2) / sqrt(2 rho A) / efficiency
  static double RotorPower(double thrust_N, const BatteryOptions& options);

 private:
  BatteryOptions options_;
  double energy_used_wh_ = 0.0;  // Wh
  double power_ = 0.0;           // W, total draw at the last Integrate()
};

}  // namespace lander::sim
