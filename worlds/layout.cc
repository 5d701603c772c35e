#include "worlds/layout.h"

#include <algorithm>
#include <cmath>

namespace lander::worlds {
namespace {

Eigen::AlignedBox2d Footprint(const Eigen::AlignedBox3d& b) {
  return Eigen::AlignedBox2d(b.min().head<2>(), b.max().head<2>());
}

}  // namespace

Layout::Layout(Scene& scene, const Ground& ground, double x_min, double x_max, double y_min,
               double y_max)
    : scene_(scene), ground_(ground), x_min_(x_min), x_max_(x_max), y_min_(y_min), y_max_(y_max) {}

bool Layout::Inside(double x, double y, double margin) const {
  return x >= x_min_ + margin && x <= x_max_ - margin && y >= y_min_ + margin &&
         y <= y_max_ - margin;
}

std::vector<int> Layout::Near(const Eigen::AlignedBox2d& box) const {
  std::vector<int> out;
  const int i0 = static_cast<int>(std::floor(box.min().x() / bin_));
  const int i1 = static_cast<int>(std::floor(box.max().x() / bin_));
  const int j0 = static_cast<int>(std::floor(box.min().y() / bin_));
  const int j1 = static_cast<int>(std::floor(box.max().y() / bin_));
  for (int i = i0; i <= i1; ++i) {
    for (int j = j0; j <= j1; ++j) {
      const auto it = bins_.find(Bin(i, j));
      if (it != bins_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double Layout::SupportTop(double x, double y) const {
  double top = ground_.Height(x, y);
  const Eigen::AlignedBox2d point(Eigen::Vector2d(x, y), Eigen::Vector2d(x, y));
  for (int k : Near(point)) {
    double lo, hi;
    if (solids_[k].VerticalSpan(x, y, &lo, &hi)) top = std::max(top, hi);
  }
  return top;
}

double Layout::RestShift(const std::vector<Solid>& group) const {
  Eigen::AlignedBox3d bounds;
  for (const Solid& s : group) bounds.extend(s.Bounds());
  const Eigen::AlignedBox2d foot = Footprint(bounds);
  const std::vector<int> below = Near(foot);

  // the support under one point, from the solids that may be below the group
  auto support = [&](double x, double y) {
    double top = ground_.Height(x, y);
    for (int k : below) {
      double lo, hi;
      if (solids_[k].VerticalSpan(x, y, &lo, &hi)) top = std::max(top, hi);
    }
    return top;
  };
  // the group's bottom over one point (+inf where the group is not)
  auto bottom = [&](double x, double y) {
    double z = HUGE_VAL;
    for (const Solid& s : group) {
      double lo, hi;
      if (s.VerticalSpan(x, y, &lo, &hi)) z = std::min(z, lo);
    }
    return z;
  };

  double shift = -HUGE_VAL;
  auto test = [&](double x, double y) {
    const double b = bottom(x, y);
    if (std::isfinite(b)) shift = std::max(shift, support(x, y) - b);
  };
  // a grid of at most 24 x 24 samples, no coarser than 5 cm for big pieces
  const Eigen::Vector2d extent = foot.sizes();
  const int nx = std::clamp(static_cast<int>(std::ceil(extent.x() / 0.05)), 4, 24);
  const int ny = std::clamp(static_cast<int>(std::ceil(extent.y() / 0.05)), 4, 24);
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      test(foot.min().x() + extent.x() * i / nx, foot.min().y() + extent.y() * j / ny);
    }
  }
  // sharp corners and edges, the group's own and those of the solids below, where a grid of
  // samples could straddle them
  const double step = std::max(0.005, std::min(extent.x() / nx, extent.y() / ny));
  auto test_edges = [&](const Solid& s) {
    const std::vector<Eigen::Vector3d> v = s.WorldVertices();
    for (const Eigen::Vector3d& p : v) {
      if (foot.contains(p.head<2>())) test(p.x(), p.y());
    }
    for (const auto& [a, b] : s.edges) {
      const Eigen::Vector2d p = v[a].head<2>(), q = v[b].head<2>();
      const int n = std::min(200, static_cast<int>((q - p).norm() / step));
      for (int i = 1; i < n; ++i) {
        const Eigen::Vector2d x = p + (q - p) * (static_cast<double>(i) / n);
        if (foot.contains(x)) test(x.x(), x.y());
      }
    }
  };
  for (const Solid& s : group) test_edges(s);
  for (int k : below) test_edges(solids_[k]);
  return std::isfinite(shift) ? shift : 0.0;
}

void Layout::Place(const std::vector<Solid>& group) {
  for (const Solid& s : group) {
    const int index = static_cast<int>(solids_.size());
    solids_.push_back(s);
    scene_.geoms.push_back(s.geom);
    const Eigen::AlignedBox2d foot = Footprint(s.Bounds());
    const int i0 = static_cast<int>(std::floor(foot.min().x() / bin_));
    const int i1 = static_cast<int>(std::floor(foot.max().x() / bin_));
    const int j0 = static_cast<int>(std::floor(foot.min().y() / bin_));
    const int j1 = static_cast<int>(std::floor(foot.max().y() / bin_));
    for (int i = i0; i <= i1; ++i) {
      for (int j = j0; j <= j1; ++j) bins_[Bin(i, j)].push_back(index);
    }
  }
}

double Layout::Drop(std::vector<Solid>& group) {
  const double shift = RestShift(group);
  for (Solid& s : group) s.Shift(shift);
  Place(group);
  return shift;
}

bool Layout::IsFree(const Eigen::Vector2d& centre, double radius, bool debris) const {
  if (!Inside(centre.x(), centre.y(), radius)) return false;
  for (const auto& r : reserved_) {
    if ((r.hard || !debris) && r.box.exteriorDistance(centre) < radius) return false;
  }
  return true;
}

}  // namespace lander::worlds
