#include "autonomy/planning/occupancy_grid.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lander::planning {
namespace {

// "no feature on this line yet": large but finite so the parabola intersections stay finite
constexpr double kFar = 1e10;

// one pass of the exact squared euclidean distance transform of Felzenszwalb and Huttenlocher
// (2012) along a line of n samples spaced `stride` apart in `data` (squared distances, in cells²)
void DistanceTransform1d(float* data, int n, int stride, std::vector<double>& f,
                         std::vector<int>& v, std::vector<double>& z) {
  for (int q = 0; q < n; ++q) f[q] = data[q * stride];
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    // z[0] is -inf, so the loop stops at k = 0 at the latest
    auto intersection = [&](int r) {
      return ((f[q] + double(q) * q) - (f[r] + double(r) * r)) / (2.0 * (q - r));
    };
    double s = intersection(v[k]);
    while (s <= z[k]) s = intersection(v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double d = q - v[k];
    data[q * stride] = static_cast<float>(d * d + f[v[k]]);
  }
}

// distance (in cells, between cell centres) from every cell to the nearest cell of `kind`
std::vector<float> CentreDistances(const std::vector<OccupancyGrid::Cell>& cells,
                                   OccupancyGrid::Cell kind, const Eigen::Vector3i& size) {
  std::vector<float> d(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) d[i] = cells[i] == kind ? 0.0f : float(kFar);
  const int n_max = size.maxCoeff();
  std::vector<double> f(n_max);
  std::vector<int> v(n_max);
  std::vector<double> z(n_max + 1);
  const int nx = size.x(), ny = size.y(), nz = size.z();
  for (int iz = 0; iz < nz; ++iz)
    for (int iy = 0; iy < ny; ++iy) DistanceTransform1d(&d[(iz * ny + iy) * nx], nx, 1, f, v, z);
  for (int iz = 0; iz < nz; ++iz)
    for (int ix = 0; ix < nx; ++ix) DistanceTransform1d(&d[iz * ny * nx + ix], ny, nx, f, v, z);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) DistanceTransform1d(&d[iy * nx + ix], nz, nx * ny, f, v, z);
  for (float& x : d) x = std::sqrt(x);
  return d;
}

}  // namespace

OccupancyGrid::OccupancyGrid(const octomap::OcTree& tree, const Eigen::Vector3d& min_W,
                             const Eigen::Vector3d& max_W)
    : resolution_(tree.getResolution()) {
  // octomap cells have their faces on multiples of the resolution
  const Eigen::Vector3d lo = (min_W / resolution_).array().floor();
  const Eigen::Vector3d hi = (max_W / resolution_).array().ceil();
  origin_W_ = lo * resolution_;
  size_ = (hi - lo).cast<int>().cwiseMax(1);
  cells_.assign(size_t(size_.prod()), Cell::kUnknown);

  const Eigen::Vector3d top_W = this->max_W();
  const octomap::point3d bbx_min(float(origin_W_.x()), float(origin_W_.y()), float(origin_W_.z()));
  const octomap::point3d bbx_max(float(top_W.x()), float(top_W.y()), float(top_W.z()));
  for (auto it = tree.begin_leafs_bbx(bbx_min, bbx_max), end = tree.end_leafs_bbx(); it != end;
       ++it) {
    const Cell cell = tree.isNodeOccupied(*it) ? Cell::kOccupied : Cell::kFree;
    const double half = 0.5 * it.getSize();
    const octomap::point3d c = it.getCoordinate();
    const Eigen::Vector3d centre(c.x(), c.y(), c.z());
    // cells whose centres lie inside the leaf (a pruned leaf spans several of our cells)
    const Eigen::Vector3i first =
        ((centre.array() - half - origin_W_.array()) / resolution_).round().cast<int>().max(0);
    const Eigen::Vector3i last =
        (((centre.array() + half - origin_W_.array()) / resolution_).round().cast<int>() - 1)
            .min(size_.array() - 1);
    for (int iz = first.z(); iz <= last.z(); ++iz)
      for (int iy = first.y(); iy <= last.y(); ++iy)
        for (int ix = first.x(); ix <= last.x(); ++ix) cells_[Linear({ix, iy, iz})] = cell;
  }
  occupied_distance_ = CentreDistances(cells_, Cell::kOccupied, size_);
  unknown_distance_ = CentreDistances(cells_, Cell::kUnknown, size_);
}

Eigen::Vector3i OccupancyGrid::IndexOf(const Eigen::Vector3d& p_W) const {
  return ((p_W - origin_W_) / resolution_).array().floor().cast<int>();
}

bool OccupancyGrid::InGrid(const Eigen::Vector3i& index) const {
  return (index.array() >= 0).all() && (index.array() < size_.array()).all();
}

OccupancyGrid::Cell OccupancyGrid::At(const Eigen::Vector3i& index) const {
  return InGrid(index) ? cells_[Linear(index)] : Cell::kUnknown;
}

Eigen::Vector3d OccupancyGrid::CellMin(const Eigen::Vector3i& index) const {
  return origin_W_ + index.cast<double>() * resolution_;
}

double OccupancyGrid::DistanceLowerBound(const Eigen::Vector3d& p_W, Cell kind) const {
  const Eigen::Vector3i index = IndexOf(p_W);
  if (kind == Cell::kFree || !InGrid(index)) return 0.0;
  // the nearest cell centre is D away from our cell's centre, which is within half a cell
  // diagonal of p; the nearest box face is within another half diagonal of its centre
  const std::vector<float>& d = kind == Cell::kOccupied ? occupied_distance_ : unknown_distance_;
  return std::max(0.0, (d[Linear(index)] - std::sqrt(3.0)) * resolution_);
}

double OccupancyGrid::DistanceTo(const Eigen::Vector3d& p_W, Cell kind, double max_distance) const {
  // the lower bound holds only while cells beyond the grid (unknown) are farther than the bound
  if (InGrid(IndexOf(p_W.array() - max_distance)) && InGrid(IndexOf(p_W.array() + max_distance))) {
    const double lower_bound = DistanceLowerBound(p_W, kind);
    if (lower_bound >= max_distance) return lower_bound;
  }
  return ExactDistance(p_W, kind, max_distance);
}

double OccupancyGrid::ExactDistance(const Eigen::Vector3d& p_W, Cell kind,
                                    double max_distance) const {
  const Eigen::Vector3i lo = IndexOf(p_W.array() - max_distance);
  const Eigen::Vector3i hi = IndexOf(p_W.array() + max_distance);
  double best_sq = std::numeric_limits<double>::infinity();
  for (int iz = lo.z(); iz <= hi.z(); ++iz) {
    for (int iy = lo.y(); iy <= hi.y(); ++iy) {
      for (int ix = lo.x(); ix <= hi.x(); ++ix) {
        const Eigen::Vector3i index(ix, iy, iz);
        if (At(index) != kind) continue;
        const Eigen::Vector3d box_min = CellMin(index);
        const Eigen::Vector3d box_max = box_min.array() + resolution_;
        const Eigen::Vector3d gap =
            (box_min - p_W).cwiseMax(p_W - box_max).cwiseMax(Eigen::Vector3d::Zero());
        best_sq = std::min(best_sq, gap.squaredNorm());
      }
    }
  }
  return std::sqrt(best_sq);
}

}  // namespace lander::planning
