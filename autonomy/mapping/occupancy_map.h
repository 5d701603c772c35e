#pragma once

#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "autonomy/msgs/stereo_frame.h"

namespace lander::mapping {

// the planning map (paper section III-C): an OctoMap built from depth images and the estimated
// camera pose.
struct OccupancyMapOptions {
  double resolution = 0.5;        // m, leaf size (paper: 0.5 m)
  double max_range = 20.0;        // m, depth beyond this only clears space up to max_range
  double min_range = 0.05;        // m, nearer depth is ignored (the stereo camera's d_min)
  int pixel_stride = 4;           // use every n-th pixel in rows and columns (down-sampling)
  double probability_hit = 0.7;   // octomap sensor model: occupancy after a hit
  double probability_miss = 0.4;  // and after a pass-through
  double clamp_min = 0.12;        // octomap clamping thresholds of the log-odds
  double clamp_max = 0.97;

  std::string Validate() const;
};

enum class Occupancy { kFree, kOccupied, kUnknown };

class OccupancyMap {
 public:
  explicit OccupancyMap(const OccupancyMapOptions& options);

  // back-projects a planar depth image (m, CV_32F, NaN invalid) through the intrinsics, moves
  // the points into W with T_W_C, and ray-casts them into the tree from the camera centre.
  // returns the number of points inserted.
  int Insert(const cv::Mat& depth, const msgs::CameraIntrinsics& intrinsics,
             const Eigen::Isometry3d& T_W_C);

  Occupancy At(const Eigen::Vector3d& p_W) const;
  // true when no occupied leaf lies within radius of p_W; unknown space counts as blocked
  // unless unknown_is_free
  bool IsClear(const Eigen::Vector3d& p_W, double radius, bool unknown_is_free) const;

  // m, W z of the mapped surface on the horizontal ring r_in..r_out (m) about centre_W: the
  // middle of the highest occupied leaf of each column of leaves there, and of those the given
  // quantile (0: the lowest, 0.5 the median). NaN when no column there has an occupied leaf
  double SurfaceHeight(const Eigen::Vector3d& centre_W, double r_in, double r_out,
                       double quantile) const;

  // writes the maximum-likelihood tree as an OctoMap .bt file (octovis, binvox tools read it)
  void Save(const std::string& path) const;

  const octomap::OcTree& tree() const { return *tree_; }
  const OccupancyMapOptions& options() const { return options_; }

 private:
  OccupancyMapOptions options_;
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace lander::mapping
