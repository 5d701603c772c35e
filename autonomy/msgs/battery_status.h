#pragma once

namespace lander::msgs {

// the flight battery as its fuel gauge reports it.
struct BatteryStatus {
  double t = 0.0;                // s, sim time of the report
  double state_of_charge = 1.0;  // 1 full .. 0 empty, by energy
  double voltage = 0.0;          // V, terminal voltage under the present load
  double power = 0.0;            // W, electrical power drawn now
};

}  // namespace lander::msgs
