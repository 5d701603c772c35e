#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace lander::cli {

// parses "x,y,z": exactly three comma-separated finite numbers, nothing else
std::optional<Eigen::Vector3d> ParseVector3(const std::string& text);

}  // namespace lander::cli
