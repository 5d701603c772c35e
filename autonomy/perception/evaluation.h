#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "autonomy/perception/site_map.h"

namespace lander::perception {

// ground truth in the shape perception can score against without knowing worlds/: a horizontal
// grid over the world, filled by the worlds module from its ground-truth safety map (what
// "safe" means — slope, roughness, clearance of one point — is that module's to define)
struct SafetyGrid {
  Eigen::Vector2d origin_W = Eigen::Vector2d::Zero();  // m, x/y of the corner of cell (0, 0)
  double resolution = 0.1;                             // m per cell
  cv::Mat safe;  // CV_8U, rows along +y_W, cols along +x_W; non-zero where a point is safe
  cv::Mat seen;  // CV_8U, same size; non-zero where the camera saw the ground; empty = all seen
  // false: a safe cell is one safe point, and a site needs its whole footprint of safe cells.
  // true: a safe cell already means the vehicle's footprint centred there is safe (the worlds
  // module fits its plane over the footprint), so a site needs only its own cell safe
  bool safe_is_footprint = false;

  std::string Validate() const;
};

struct SiteEvaluation {
  int sites = 0;              // final sites scored
  int safe_sites = 0;         // whose whole footprint is safe in ground truth
  int safe_regions = 0;       // seen safe regions at least one footprint across
  int regions_with_site = 0;  // of those, the ones holding a site
  double precision = 0.0;     // safe_sites / sites; NaN without sites (nothing was claimed)
  double recall = 0.0;        // regions_with_site / safe_regions; NaN without safe regions
};

// precision = fraction of final sites whose footprint (a disc of footprint_radius) is safe;
// recall = fraction of safe regions at least one footprint across, inside the area seen, that
// hold a site. regions are connected components of the seen cells where a footprint is safe:
// the safe cells eroded by the footprint, or, when safe_is_footprint, the safe cells themselves,
// keeping those of at least a footprint's area (smaller ones are slivers the vehicle fits into
// with no margin at all)
SiteEvaluation EvaluateSites(const std::vector<LandingSite>& sites, const SafetyGrid& truth,
                             double footprint_radius);

}  // namespace lander::perception
