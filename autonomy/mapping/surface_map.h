#pragma once

// the top surface the downward camera saw, on a fine horizontal grid (2.5-D): what the final
// descent needs and the 0.5 m planning OctoMap cannot give. a leaf of the OctoMap is occupied by
// any point inside it, so beside a slab a 0.4 m block 0.7 m from the site blocks a 0.65 m descent
// column (its leaf's box reaches into it) and a 5 cm brick counts as a leaf 0.5 m tall. a camera
// looking down sees the top of whatever stands in a column, overhangs included, so the surface
// per cell is what the descent column needs.
//
// each cell keeps the mean height of every point that fell into it: depth noise averages out
// over the frames (the highest point, or the highest per-frame mean, climbs with the noise's
// tail: 0.6 m over a flat pad on the gt_noise depth of a 12 m survey). a cell a vertical face
// passes through holds the face's points too and sits between its top and its foot; the cell
// next to it on the top holds the top, so an obstacle is found at most one cell farther out.

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>
#include <unordered_map>

#include "autonomy/msgs/stereo_frame.h"

namespace lander::mapping {

struct SurfaceMapOptions {
  double cell_size = 0.1;   // m, edge of a cell (the operator mesh's 0.1 m)
  int pixel_stride = 2;     // use every n-th pixel in rows and columns
  double min_range = 0.05;  // m, nearer depth is ignored (the stereo camera's d_min)
  double max_range = 20.0;  // m, farther depth is ignored (d_max)

  std::string Validate() const;
};

class SurfaceMap {
 public:
  // throws std::invalid_argument naming the field of invalid options
  explicit SurfaceMap(const SurfaceMapOptions& options);

  // back-projects a planar depth image (m, CV_32F, NaN invalid) through the intrinsics into W
  // with T_W_C and adds each point to the mean of the cell it falls in. returns the points used
  // (0 for an image of another type)
  int Insert(const cv::Mat& depth, const msgs::CameraIntrinsics& intrinsics,
             const Eigen::Isometry3d& T_W_C);

  // m, W z of the surface in the cell holding (x, y): the mean of its points; NaN where none fell
  double TopAt(double x, double y) const { return TopOf(CellOf(x, y)); }
  double TopOf(const Eigen::Vector2i& cell) const;  // the same for a cell
  // the cell holding (x, y): its index and its centre
  Eigen::Vector2i CellOf(double x, double y) const;
  Eigen::Vector2d CellCentre(const Eigen::Vector2i& cell) const;
  // m^2, the seen cells whose centres lie within radius (m, horizontal) of centre_W and whose
  // top lies below z (m, W): how much of the ground round a point drops away under it
  double AreaBelow(const Eigen::Vector2d& centre_W, double radius, double z) const;

  std::size_t cells_seen() const { return cells_seen_; }
  std::size_t memory_bytes() const;  // the allocated blocks
  const SurfaceMapOptions& options() const { return options_; }

 private:
  static constexpr int kBlock = 16;  // cells along a block's edge (the unit of allocation)
  struct Cell {
    float mean_z = 0.0f;  // m
    uint32_t points = 0;
  };
  struct Block {
    Cell cells[kBlock * kBlock];
  };
  static int64_t BlockKey(int bx, int by);
  Cell* FindCell(const Eigen::Vector2i& cell, bool allocate);
  const Cell* FindCell(const Eigen::Vector2i& cell) const;

  SurfaceMapOptions options_;
  std::unordered_map<int64_t, Block> blocks_;
  std::size_t cells_seen_ = 0;
};

}  // namespace lander::mapping
