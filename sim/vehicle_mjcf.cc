#include "sim/vehicle_mjcf.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "sim/rotor_layout.h"

namespace lander::sim {
namespace {

// "x y z" with round-trip precision, so the model holds exactly the options' numbers
std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(17);
  out << v.x() << ' ' << v.y() << ' ' << v.z();
  return out.str();
}

std::string Quat(const Eigen::Quaterniond& q) {
  std::ostringstream out;
  out.precision(17);
  out << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
  return out.str();
}

std::string Num(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

}  // namespace

std::string BuildMjcf(const WorldMjcf& world, const VehicleOptions& v,
                      const StereoCameraOptions& camera, const StartPose& start, double timestep,
                      int max_contacts) {
  namespace n = mjcf_names;
  const RotorLayout layout = RotorLayout::QuadX(v.arm_length);
  const double rotor_z = 0.05;  // rotor plane above the body origin
  const double foot_z = -(v.gear_height - v.foot_radius);
  // small clearance so the feet do not start inside the ground
  const Eigen::Vector3d p_W_body = start.p_W + Eigen::Vector3d(0, 0, v.gear_height + 1e-3);
  const Eigen::Quaterniond q_W_B(Eigen::AngleAxisd(start.yaw, Eigen::Vector3d::UnitZ()));

  // optical frame C in B for a downward camera whose image top points forward:
  // x_C = -y_B (right), y_C = -x_B (down the image = backwards), z_C = -z_B (down)
  Eigen::Matrix3d R_B_C;
  R_B_C.col(0) = -Eigen::Vector3d::UnitY();
  R_B_C.col(1) = -Eigen::Vector3d::UnitX();
  R_B_C.col(2) = -Eigen::Vector3d::UnitZ();
  const Eigen::Quaterniond q_B_C(R_B_C);
  const Eigen::Quaterniond q_B_camera = q_B_C * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());

  std::ostringstream x;
  x << "<mujoco model=\"lander\">\n"
    << "  <compiler angle=\"radian\"/>\n"
    << "  <option timestep=\"" << Num(timestep) << "\" gravity=\"0 0 " << Num(-kGravity)
    << "\"/>\n"
    // mujoco 2.2's default contact buffer (100) overflows when the vehicle lies on rubble (a
    // heightfield gives up to 50 contacts per geom). only the vehicle collides (the world is
    // static), and 2.2 allocates njmax^2 doubles (efc_AR), so size for the vehicle: 8000 rows
    // cost 512 MB and seconds per load; 2000 cost 32 MB and hold 500 pyramidal contacts
    << "  <size nconmax=\"" << max_contacts << "\" njmax=\"" << 4 * max_contacts << "\"/>\n"
    << "  <statistic extent=\"1\" center=\"0 0 0\"/>\n"
    << "  <visual>\n"
    << "    <global offwidth=\"" << camera.width << "\" offheight=\"" << camera.height << "\"/>\n"
    << "    <quality offsamples=\"0\"/>\n"
    << "    <map znear=\"" << Num(camera.znear) << "\" zfar=\"" << Num(camera.zfar) << "\"/>\n"
    << "  </visual>\n"
    << "  <asset>" << world.assets << "\n  </asset>\n"
    << "  <worldbody>" << world.worldbody << "\n"
    << "    <body name=\"" << n::kVehicleBody << "\" pos=\"" << Vec(p_W_body) << "\" quat=\""
    << Quat(q_W_B) << "\">\n"
    << "      <freejoint name=\"vehicle_root\"/>\n"
    << "      <inertial pos=\"0 0 0\" mass=\"" << Num(v.mass) << "\" diaginertia=\""
    << Vec(v.inertia) << "\"/>\n"
    << "      <site name=\"" << n::kImuSite << "\" pos=\"0 0 0\"/>\n"
    << "      <geom name=\"body\" type=\"box\" size=\"0.11 0.09 0.04\" rgba=\".15 .15 .17 1\"/>\n";
  for (int i = 0; i < kRotorCount; ++i) {
    const Eigen::Vector2d& r = layout.position_B[i];
    const Eigen::Vector3d rotor(r.x(), r.y(), rotor_z);
    x << "      <geom name=\"arm" << i << "\" type=\"capsule\" size=\"0.015\" fromto=\"0 0 0 "
      << Vec(rotor - Eigen::Vector3d(0, 0, rotor_z)) << "\" rgba=\".2 .2 .22 1\"/>\n"
      << "      <geom name=\"" << n::kRotorPrefix << i << "\" type=\"cylinder\" size=\""
      << Num(v.rotor_radius) << " 0.006\" pos=\"" << Vec(rotor) << "\" rgba=\".6 .6 .65 .35\"/>\n"
      << "      <site name=\"" << n::kRotorPrefix << i << "\" pos=\"" << Vec(rotor) << "\"/>\n";
  }
  const double s = v.gear_half_span;
  const Eigen::Vector3d corners[kRotorCount] = {{s, -s, 0}, {-s, s, 0}, {s, s, 0}, {-s, -s, 0}};
  for (int i = 0; i < kRotorCount; ++i) {
    const Eigen::Vector3d foot = corners[i] + Eigen::Vector3d(0, 0, foot_z);
    const Eigen::Vector3d hip = 0.5 * corners[i] + Eigen::Vector3d(0, 0, -0.04);
    x << "      <geom name=\"" << n::kLegPrefix << i
      << "\" type=\"capsule\" size=\"0.008\" fromto=\"" << Vec(hip) << ' ' << Vec(foot)
      << "\" rgba=\".8 .8 .8 1\"/>\n"
      << "      <geom name=\"" << n::kFootPrefix << i << "\" type=\"sphere\" size=\""
      << Num(v.foot_radius) << "\" pos=\"" << Vec(foot) << "\" friction=\"" << Num(v.foot_friction)
      << " 0.005 0.0001\" rgba=\".1 .1 .1 1\"/>\n";
  }
  const double half_baseline = 0.5 * camera.baseline;
  const std::pair<const char*, double> eyes[] = {{n::kStereoLeft, half_baseline},
                                                 {n::kStereoRight, -half_baseline}};
  for (const auto& [name, y] : eyes) {
    const Eigen::Vector3d p_B(0, y, -camera.drop);
    x << "      <site name=\"" << name << "\" pos=\"" << Vec(p_B) << "\" quat=\"" << Quat(q_B_C)
      << "\"/>\n"
      << "      <camera name=\"" << name << "\" pos=\"" << Vec(p_B) << "\" quat=\""
      << Quat(q_B_camera) << "\" fovy=\"" << Num(camera.fovy_deg) << "\"/>\n";
  }
  x << "    </body>\n"
    << "  </worldbody>\n"
    << "  <contact>" << world.contact << "\n  </contact>\n"
    << "  <actuator>\n";
  // thrust along the rotor axis plus the rotor's reaction torque about it; dyntype "filter"
  // is mujoco's first-order lag: d(thrust)/dt = (command - thrust) / motor_time_constant
  for (int i = 0; i < kRotorCount; ++i) {
    x << "    <general name=\"motor" << i << "\" site=\"" << n::kRotorPrefix << i
      << "\" gear=\"0 0 1 0 0 " << Num(layout.reaction_sign[i] * v.yaw_moment_coefficient)
      << "\" dyntype=\"filter\" dynprm=\"" << Num(v.motor_time_constant)
      << "\" ctrllimited=\"true\" ctrlrange=\"0 " << Num(v.thrust_max) << "\"/>\n";
  }
  x << "  </actuator>\n"
    << "  <sensor>\n"
    << "    <accelerometer name=\"" << n::kAccelerometer << "\" site=\"" << n::kImuSite << "\"/>\n"
    << "    <gyro name=\"" << n::kGyro << "\" site=\"" << n::kImuSite << "\"/>\n"
    << "  </sensor>\n"
    << "</mujoco>\n";
  return x.str();
}

}  // namespace lander::sim
