// a downward camera flown over a world on a lawn-mower grid, rendering ground-truth depth, with
// both landing-site detectors fed every frame and scored against the world's ground truth.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "sim/scoring/detection_score.h"
#include "sim/world_mjcf.h"

namespace lander::scoring {

// left-camera positions at `altitude` over `area`, lanes along x spacing.y() apart, frames
// spacing.x() apart along them, alternate lanes flown back (boustrophedon)
std::vector<Eigen::Vector3d> LawnMower(const Eigen::AlignedBox2d& area,
                                       const Eigen::Vector2d& spacing, double altitude);

struct SurveyResult {
  DetectionScore paper;  // the paper's detector, "sim" preset
  DetectionScore px4;    // the PX4 safe landing planner baseline, same preset otherwise
  int frames = 0;
  int paper_sites = 0, px4_sites = 0;
  double seen_fraction = 0.0;       // of the truth grid's cells
  double seen_safe_fraction = 0.0;  // of the seen cells, the safe ones
};

// the ground truth over truth_area, the vehicle's stereo rig (gt depth) at each position (level,
// heading east), both detectors through SitePipeline; footprint: the ground truth's
SurveyResult Survey(const sim::WorldMjcf& world, const Eigen::AlignedBox2d& truth_area,
                    const std::vector<Eigen::Vector3d>& left_camera_positions);

}  // namespace lander::scoring
