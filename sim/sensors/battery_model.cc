#include "sim/sensors/battery_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/validation.h"

namespace lander::sim {

std::string BatteryOptions::Validate() const {
  if (!IsPositive(rate)) return FieldError("rate", rate, "must be > 0");
  if (!IsPositive(capacity)) return FieldError("capacity", capacity, "must be > 0");
  if (!(IsNonNegative(initial_state_of_charge) && initial_state_of_charge <= 1.0)) {
    return FieldError("initial_state_of_charge", initial_state_of_charge, "must be in [0, 1]");
  }
  if (cells < 1) return FieldError("cells", cells, "must be >= 1");
  if (!IsPositive(cell_voltage_full)) {
    return FieldError("cell_voltage_full", cell_voltage_full, "must be > 0");
  }
  if (!(IsPositive(cell_voltage_empty) && cell_voltage_empty < cell_voltage_full)) {
    std::ostringstream rule;
    rule << "must be > 0 and < cell_voltage_full (" << cell_voltage_full << ")";
    return FieldError("cell_voltage_empty", cell_voltage_empty, rule.str());
  }
  if (!IsNonNegative(internal_resistance)) {
    return FieldError("internal_resistance", internal_resistance, "must be >= 0");
  }
  if (!IsPositive(rotor_radius)) return FieldError("rotor_radius", rotor_radius, "must be > 0");
  if (!IsPositive(air_density)) return FieldError("air_density", air_density, "must be > 0");
  if (!(IsPositive(propulsion_efficiency) && propulsion_efficiency <= 1.0)) {
    return FieldError("propulsion_efficiency", propulsion_efficiency, "must be in (0, 1]");
  }
  if (!IsNonNegative(avionics_power)) {
    return FieldError("avionics_power", avionics_power, "must be >= 0");
  }
  return "";
}

BatteryModel::BatteryModel(const BatteryOptions& options) : options_(options) {
  ValidOrThrow(options_, "BatteryOptions");
}

double BatteryModel::RotorPower(double thrust_N, const BatteryOptions& options) {
  // ideal momentum theory in hover: induced power T * v_i with v_i = sqrt(T / (2 rho A));
  // a rotor cannot give energy back, so negative thrust draws nothing
  const double thrust = std::max(0.0, thrust_N);
  const double disk_area = std::numbers::pi * options.rotor_radius * options.rotor_radius;
  return std::pow(thrust, 1.5) / std::sqrt(2.0 * options.air_density * disk_area) /
         options.propulsion_efficiency;
}

void BatteryModel::Integrate(double dt, const std::array<double, 4>& rotor_thrusts_N) {
  power_ = options_.avionics_power;
  for (double thrust : rotor_thrusts_N) power_ += RotorPower(thrust, options_);
  energy_used_wh_ += power_ * std::max(0.0, dt) / 3600.0;
}

msgs::BatteryStatus BatteryModel::Status(double t) const {
  msgs::BatteryStatus status;
  status.t = t;
  status.power = power_;
  status.state_of_charge =
      std::clamp(options_.initial_state_of_charge - energy_used_wh_ / options_.capacity, 0.0, 1.0);

  const double ocv = options_.cells * (options_.cell_voltage_empty +
                                       (options_.cell_voltage_full - options_.cell_voltage_empty) *
                                           status.state_of_charge);
  // terminal voltage V = ocv - (P / V) R, the larger root of V^2 - ocv V + P R = 0. with no
  // real root the pack cannot deliver P through R at all; report ocv / 2, the voltage at its
  // maximum deliverable power ocv^2 / 4R, i.e. the closest it gets (the sag stays continuous)
  const double discriminant = ocv * ocv - 4.0 * power_ * options_.internal_resistance;
  status.voltage = discriminant < 0.0 ? ocv / 2.0 : (ocv + std::sqrt(discriminant)) / 2.0;
  return status;
}

}  // namespace lander::sim
