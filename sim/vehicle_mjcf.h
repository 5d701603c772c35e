#pragma once

#include <Eigen/Core>
#include <string>

#include "sim/camera_options.h"
#include "sim/vehicle_options.h"
#include "sim/world_mjcf.h"

namespace lander::sim {

// names in the generated model that the simulator, the scorer and the renderer look up.
// geoms whose name starts with a prefix belong to that class of part.
namespace mjcf_names {
inline constexpr char kVehicleBody[] = "vehicle";
inline constexpr char kImuSite[] = "imu";
inline constexpr char kAccelerometer[] = "imu_accelerometer";
inline constexpr char kGyro[] = "imu_gyro";
inline constexpr char kFootPrefix[] = "foot";    // foot0..foot3: touching the world is landing
inline constexpr char kLegPrefix[] = "leg";      // gear struts: not a crash, but not feet either
inline constexpr char kRotorPrefix[] = "rotor";  // rotor discs (geoms) and thrust sites
// the stereo pair: a site and a camera of the same name for each. a site frame is the OpenCV
// optical frame C of its camera; the mujoco camera looks along its own -z with +y up, i.e. it is
// C turned 180 degrees about x_C
inline constexpr char kStereoLeft[] = "stereo_left";
inline constexpr char kStereoRight[] = "stereo_right";
}  // namespace mjcf_names

// where the vehicle starts: the point on the ground below its body origin, and its heading
struct StartPose {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m; the feet rest at this height
  double yaw = 0.0;                               // rad, heading of x_B from east, CCW
};

// contacts mujoco's buffer holds (nconmax; the constraint buffer holds four rows each, a
// pyramidal contact of condim 3). the most the shipped scenarios ever needed is reported in
// result.json (physics.peak_contacts); an overflow drops contacts and voids the run
inline constexpr int kDefaultMaxContacts = 500;

// the whole MJCF document: world plus vehicle (free body, rotors as site actuators with a
// first-order lag, imu sensors, the stereo cameras), integrated at the given timestep (s).
// depth-buffer clip planes are absolute metres (the model's extent is fixed at 1), and the
// off-screen buffer is the camera's size without multisampling, as depth needs
std::string BuildMjcf(const WorldMjcf& world, const VehicleOptions& vehicle,
                      const StereoCameraOptions& camera, const StartPose& start, double timestep,
                      int max_contacts = kDefaultMaxContacts);

}  // namespace lander::sim
