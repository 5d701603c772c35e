#include "sim/contact_monitor.h"

#include <string_view>

#include "sim/mujoco_model.h"
#include "sim/vehicle_mjcf.h"

namespace lander::sim {

int ContactReport::FeetInContact() const {
  int n = 0;
  for (bool c : foot_in_contact) n += c;
  return n;
}

ContactMonitor::ContactMonitor(const mjModel* m)
    : part_of_geom_(m->ngeom, Part::kWorld), foot_index_(m->ngeom, -1), geom_name_(m->ngeom) {
  const int vehicle = RequireId(m, mjOBJ_BODY, mjcf_names::kVehicleBody);
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    geom_name_[g] = name ? name : "geom" + std::to_string(g);
    if (m->body_rootid[m->geom_bodyid[g]] != vehicle) continue;
    const std::string_view n = geom_name_[g];
    if (n.starts_with(mjcf_names::kFootPrefix)) {
      part_of_geom_[g] = Part::kFoot;
      foot_index_[g] =
          std::stoi(std::string(n.substr(std::string_view(mjcf_names::kFootPrefix).size())));
    } else if (n.starts_with(mjcf_names::kLegPrefix)) {
      part_of_geom_[g] = Part::kLeg;
    } else {
      part_of_geom_[g] = Part::kCrash;  // body, arms, rotors: anything else on the vehicle
    }
  }
}

void ContactMonitor::Update(const mjData* d, double t, const Eigen::Vector3d& v_W) {
  report_.foot_in_contact.fill(false);
  report_.leg_contact = false;
  report_.crash_contact = false;
  for (int i = 0; i < d->ncon; ++i) {
    const int g1 = d->contact[i].geom1;
    const int g2 = d->contact[i].geom2;
    const Part p1 = part_of_geom_[g1];
    const Part p2 = part_of_geom_[g2];
    // one side must be the vehicle and the other the world (the vehicle is a single body, so
    // mujoco never reports it against itself)
    if ((p1 == Part::kWorld) == (p2 == Part::kWorld)) continue;
    const int g = p1 == Part::kWorld ? g2 : g1;
    switch (part_of_geom_[g]) {
      case Part::kFoot:
        report_.foot_in_contact[foot_index_[g]] = true;
        break;
      case Part::kLeg:
        report_.leg_contact = true;
        break;
      case Part::kCrash:
        if (!report_.crash_contact && !report_.ever_crash_contact) {
          report_.first_crash_time = t;
          report_.first_crash_part = geom_name_[g];
        }
        report_.crash_contact = true;
        break;
      case Part::kWorld:
        break;
    }
  }
  report_.ever_leg_contact |= report_.leg_contact;
  report_.ever_crash_contact |= report_.crash_contact;
  const int feet = report_.FeetInContact();
  if (feet == 0 && !report_.leg_contact && !report_.crash_contact) {
    airborne_ = true;
  } else if (airborne_ && feet > 0) {
    if (report_.touchdown_count == 0) {
      report_.touchdown_time = t;
      report_.impact_velocity_W = v_W;
    }
    ++report_.touchdown_count;
    airborne_ = false;
  }
}

}  // namespace lander::sim
