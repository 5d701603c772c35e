#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lander::fly {

// `lander fly`: take off, fly waypoints with the ground-truth demo pilot, hover.
struct FlyOptions {
  uint64_t seed = 0;
  double duration = 30.0;                    // s of sim time
  double takeoff_altitude = 3.0;             // m, first climb straight up from the launch point
  std::vector<Eigen::Vector3d> waypoints_W;  // m, flown after the takeoff point
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();  // m/s, steady wind (gusts scale with it)

  std::string Validate() const;
};

struct FlyResult {
  std::string trajectory_csv;  // t,x,y,z,qw,qx,qy,qz,vx,vy,vz every 0.02 s of sim time
  nlohmann::json summary;
  bool ok = false;  // no divergence and no crash contact
};

FlyResult RunFly(const FlyOptions& options);

// writes trajectory.csv and summary.json into dir (created if missing); each file is written
// beside its final name and renamed into place, so a reader never sees half a file
void WriteFlyOutputs(const FlyResult& result, const std::filesystem::path& dir);

}  // namespace lander::fly
