#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace octomap {
class OcTree;
}

namespace lander::planning {

// a dense snapshot of an OctoMap over a box, on the tree's own voxel lattice. the planner asks
// tens of thousands of "how far is the nearest occupied cell" questions; an octree search costs
// microseconds each, a grid lookup nanoseconds, and distance transforms answer most questions
// without looking at any neighbour.
class OccupancyGrid {
 public:
  enum class Cell : std::uint8_t { kFree, kOccupied, kUnknown };

  // covers [min_W, max_W] rounded out to whole voxels of the tree (cells outside read kUnknown)
  OccupancyGrid(const octomap::OcTree& tree, const Eigen::Vector3d& min_W,
                const Eigen::Vector3d& max_W);

  double resolution() const { return resolution_; }
  const Eigen::Vector3i& size() const { return size_; }
  Eigen::Vector3d min_W() const { return origin_W_; }
  Eigen::Vector3d max_W() const { return origin_W_ + size_.cast<double>() * resolution_; }

  Eigen::Vector3i IndexOf(const Eigen::Vector3d& p_W) const;
  bool InGrid(const Eigen::Vector3i& index) const;
  Cell At(const Eigen::Vector3i& index) const;
  Eigen::Vector3d CellMin(const Eigen::Vector3i& index) const;  // lower corner, m in W

  // distance (m) from p_W to the nearest cell box of the given kind. exact whenever the answer
  // is below max_distance; otherwise some value >= max_distance (possibly infinity).
  double DistanceTo(const Eigen::Vector3d& p_W, Cell kind, double max_distance) const;
  // a cheap lower bound (m) on the same distance from the distance transform alone (0 off the
  // grid): how far p may move before it could touch such a cell
  double DistanceLowerBound(const Eigen::Vector3d& p_W, Cell kind) const;

 private:
  int Linear(const Eigen::Vector3i& index) const {
    return (index.z() * size_.y() + index.y()) * size_.x() + index.x();
  }
  double ExactDistance(const Eigen::Vector3d& p_W, Cell kind, double max_distance) const;

  double resolution_ = 0.0;
  Eigen::Vector3d origin_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i size_ = Eigen::Vector3i::Zero();
  std::vector<Cell> cells_;
  // euclidean distance between cell centres to the nearest occupied / unknown cell, in cells
  std::vector<float> occupied_distance_;
  std::vector<float> unknown_distance_;
};

}  // namespace lander::planning
