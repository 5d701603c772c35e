#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "sim/rotor_layout.h"

namespace lander::sim {

// which vehicle parts touch the world: now, and over the whole run so far.
struct ContactReport {
  // this step
  std::array<bool, kRotorCount> foot_in_contact{};  // foot i touches the world
  bool leg_contact = false;                         // a gear strut touches the world
  bool crash_contact = false;                       // body, an arm or a rotor touches the world

  // since the start of the run
  bool ever_leg_contact = false;
  bool ever_crash_contact = false;
  double first_crash_time = std::numeric_limits<double>::quiet_NaN();  // s
  std::string first_crash_part;  // name of the vehicle geom in the first crash contact

  // a touchdown is a foot meeting the world after the vehicle was airborne (no contact at all);
  // a vehicle that starts on the ground has not touched down until it flies and comes back
  int touchdown_count = 0;  // more than one means it bounced or took off again
  double touchdown_time = std::numeric_limits<double>::quiet_NaN();  // s, of the first touchdown
  // vehicle velocity in W at the first touchdown (m/s)
  Eigen::Vector3d impact_velocity_W = Eigen::Vector3d::Zero();

  int FeetInContact() const;
};

// classifies mujoco's contact list every step by the vehicle geom involved (see mjcf_names).
class ContactMonitor {
 public:
  explicit ContactMonitor(const mjModel* m);

  // call after collision detection for the state at time t, with the vehicle velocity then
  void Update(const mjData* d, double t, const Eigen::Vector3d& v_W);
  const ContactReport& report() const { return report_; }

 private:
  enum class Part { kWorld, kFoot, kLeg, kCrash };
  std::vector<Part> part_of_geom_;  // indexed by geom id
  std::vector<int> foot_index_;     // indexed by geom id, -1 unless a foot
  std::vector<std::string> geom_name_;
  ContactReport report_;
  bool airborne_ = false;
};

}  // namespace lander::sim
