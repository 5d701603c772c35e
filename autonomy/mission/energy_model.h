#pragma once

#include <Eigen/Core>
#include <string>

namespace lander::mission {

// the energy estimate that ranks sites under low battery. a multirotor in slow flight draws
// about its hover power whatever it does, so the energy to reach a site is
//   E = P_hover * (d_horizontal / v_cruise + |dz| / v_vertical) + max(0, dz) * m g / eta_climb
// hover power over the time of flight, plus the potential energy of any climb at the motors'
// efficiency (descending gives nothing back). P_hover is the battery's measured power once it
// has reported, so the estimate follows the real vehicle; the option is the prior.
struct EnergyModelOptions {
  double hover_power = 250.0;     // W, electrical power in hover (prior, before battery reports)
  double cruise_speed = 1.0;      // m/s, horizontal speed of the flight to the site
  double vertical_speed = 0.5;    // m/s, climb and descent speed
  double mass = 2.4;              // kg, the vehicle with battery
  double climb_efficiency = 0.5;  // electrical to potential energy, (0, 1]
  double gravity = 9.81;          // m/s^2

  std::string Validate() const;
};

// J to fly from p_W to the site site_W (both m in W) at power_W (W, the hover power to use)
double EnergyToReach(const EnergyModelOptions& options, double power_W, const Eigen::Vector3d& p_W,
                     const Eigen::Vector3d& site_W);

}  // namespace lander::mission
