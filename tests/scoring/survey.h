// a downward camera flown over a world on a lawn-mower grid, rendering depth (ground truth by
// default, or noisy / stereo-matched), with both landing-site detectors fed every frame and scored
// against the world's ground truth.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "app/scoring/detection_score.h"
#include "render/stereo_rig.h"
#include "sim/world_mjcf.h"

namespace lander::scoring {

// left-camera positions at `altitude` over `area`, lanes along x spacing.y() apart, frames
// spacing.x() apart along them, alternate lanes flown back (boustrophedon)
std::vector<Eigen::Vector3d> LawnMower(const Eigen::AlignedBox2d& area,
                                       const Eigen::Vector2d& spacing, double altitude);

// what the detectors see: the rig's depth mode (and its noise or matcher) and the paper's preset
struct SurveyOptions {
  render::StereoRigOptions rig;  // gt by default
  std::string preset = "sim";    // perception::Preset name, for both detectors
};

struct SurveyResult {
  DetectionScore paper;  // the paper's detector, options.preset
  DetectionScore px4;    // the PX4 safe landing planner baseline, same preset otherwise
  int frames = 0;
  int paper_sites = 0, px4_sites = 0;
  double seen_fraction = 0.0;       // of the truth grid's cells
  double seen_safe_fraction = 0.0;  // of the seen cells, the safe ones
};

// the ground truth over truth_area, the vehicle's stereo rig (options.rig's depth) at each
// position (level, heading east), both detectors through SitePipeline; footprint: the ground
// truth's. the seen mask is marked from ground-truth depth whatever the rig's mode, so the
// detectors are scored on the same ground
SurveyResult Survey(const sim::WorldMjcf& world, const Eigen::AlignedBox2d& truth_area,
                    const std::vector<Eigen::Vector3d>& left_camera_positions,
                    const SurveyOptions& options = {});

}  // namespace lander::scoring
