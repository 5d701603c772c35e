// the survey's lawn-mower path in the tests: the mission's own corners (autonomy/mission/
// leg_path.h), and camera positions spaced along them
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace lander::test_support {

// positions at `altitude` every frame_spacing m along the lanes of mission::LawnMowerCorners over
// area (lanes along x, at most lane_spacing apart), each lane from the end of the one before
// (boustrophedon); along a lane from its west end, both ends included when the spacing divides it
std::vector<Eigen::Vector3d> LawnMowerFrames(const Eigen::AlignedBox2d& area, double frame_spacing,
                                             double lane_spacing, double altitude);

}  // namespace lander::test_support
