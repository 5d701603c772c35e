#pragma once

#include <Eigen/Core>
#include <string>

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
// stereo optical centres; each site frame is the OpenCV optical frame C of that camera
inline constexpr char kStereoLeftSite[] = "stereo_left";
inline constexpr char kStereoRightSite[] = "stereo_right";
}  // namespace mjcf_names

// where the vehicle starts: the point on the ground below its body origin, and its heading
struct StartPose {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m; the feet rest at this height
  double yaw = 0.0;                               // rad, heading of x_B from east, CCW
};

// the whole MJCF document: world plus vehicle (free body, rotors as site actuators with a
// first-order lag, imu sensors), integrated at the given timestep (s)
std::string BuildMjcf(const WorldMjcf& world, const VehicleOptions& vehicle, const StartPose& start,
                      double timestep);

}  // namespace lander::sim
