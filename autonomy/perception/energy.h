#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace lander::perception {

struct EnergyStats {
  float min = 0.0f;  // m, range of the distance over valid pixels
  float max = 0.0f;
};

// J_EC: the paper approximates the energy integral by the 3D Euclidean distance from the vehicle
// to each pixel's point. points are camera-centred and world-oriented (see BackProjectToWorld),
// so the distance is |P + (p_camera - p_vehicle)|. j_ec holds that distance in metres (NaN where
// invalid); the sign is chosen in the decision map: less energy scores higher (1 - normalised).
EnergyStats ComputeEnergy(const cv::Mat& points, const Eigen::Vector3d& camera_minus_vehicle_W,
                          const cv::Mat& valid, cv::Mat& j_ec);

}  // namespace lander::perception
