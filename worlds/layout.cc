#include "worlds/layout.h"

#include <algorithm>
#include <cmath>

namespace lander::worlds {
namespace {

Eigen::AlignedBox2d Footprint(const Eigen::AlignedBox3d& b) {
  return Eigen::AlignedBox2d(b.min().head<2>(), b.max().head<2>());
}

// points on the solid's surface in W whose hull is the solid's (polytopes: the vertices) or
// close to it (round shapes: rings of 16 directions at 7 latitudes of the unit sphere, mapped
// onto the shape)
std::vector<Eigen::Vector3d> OutlinePoints(const Solid& s) {
  if (!s.vertices.empty()) return s.WorldVertices();
  std::vector<Eigen::Vector3d> out;
  const Eigen::Matrix3d R = s.geom.quat.toRotationMatrix();
  const Eigen::Vector3d& size = s.geom.size;
  for (int i = -3; i <= 3; ++i) {
    const double lat = i * M_PI / 6.0;
    for (int j = 0; j < 16; ++j) {
      const double lon = j * M_PI / 8.0;
      const Eigen::Vector3d u(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                              std::sin(lat));
      Eigen::Vector3d local;
      switch (s.geom.type) {
        case GeomType::kSphere:
          local = size[0] * u;
          break;
        case GeomType::kEllipsoid:
          local = u.cwiseProduct(size);
          break;
        case GeomType::kCapsule:  // a sphere of the radius split at the equator by the length
          local = size[0] * u + Eigen::Vector3d(0, 0, (i > 0 ? 1 : i < 0 ? -1 : 0) * size[1]);
          break;
        default:  // cylinder: its two rims
          local = Eigen::Vector3d(size[0] * std::cos(lon), size[0] * std::sin(lon),
                                  (i >= 0 ? 1 : -1) * size[1]);
          break;
      }
      out.push_back(s.geom.pos + R * local);
    }
  }
  return out;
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

void Layout::Place(const std::vector<Solid>& group, int structure) {
  for (const Solid& s : group) {
    const int index = static_cast<int>(solids_.size());
    solids_.push_back(s);
    if (structure >= 0) structures_.at(structure).solids.push_back(index);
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

double Layout::Drop(std::vector<Solid>& group, int structure) {
  const double shift = RestShift(group);
  for (Solid& s : group) s.Shift(shift);
  Place(group, structure);
  return shift;
}

int Layout::AddStructure(StructureKind kind, const std::string& name) {
  structures_.push_back({kind, name, {}, {}});
  return static_cast<int>(structures_.size()) - 1;
}

void Layout::AddStructurePoints(int structure, const std::vector<Eigen::Vector3d>& points_W) {
  std::vector<Eigen::Vector3d>& extra = structures_.at(structure).extra;
  extra.insert(extra.end(), points_W.begin(), points_W.end());
}

std::vector<Structure> Layout::Structures() const {
  std::vector<Structure> out;
  for (const Tagged& tagged : structures_) {
    std::vector<Eigen::Vector3d> points = tagged.extra;
    for (int k : tagged.solids) {
      const std::vector<Eigen::Vector3d> outline = OutlinePoints(solids_[k]);
      points.insert(points.end(), outline.begin(), outline.end());
    }
    if (points.empty()) continue;
    Structure s;
    s.id = static_cast<int>(out.size());
    s.kind = tagged.kind;
    s.name = tagged.name;
    std::vector<Eigen::Vector2d> xy;
    s.top_height = -HUGE_VAL;
    for (const Eigen::Vector3d& p : points) {
      xy.push_back(p.head<2>());
      s.top_height = std::max(s.top_height, p.z());
    }
    s.footprint = ConvexHull(std::move(xy));
    MinimumEnclosingCircle(s.footprint, &s.centre, &s.radius);
    s.ground_height = StreetHeight(s.footprint);
    out.push_back(std::move(s));
  }
  return out;
}

double Layout::StreetHeight(const std::vector<Eigen::Vector2d>& footprint) const {
  // the bare ground on a ring 0.5 m to 2 m outside the footprint, sampled every 0.25 m: the
  // street beside it, under nothing that was placed (what a structure's height is measured from)
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& p : footprint) box.extend(p);
  std::vector<double> heights;
  const double step = 0.25, reach = 2.0;
  for (double x = box.min().x() - reach; x <= box.max().x() + reach; x += step) {
    for (double y = box.min().y() - reach; y <= box.max().y() + reach; y += step) {
      if (!Inside(x, y)) continue;
      const double d = DistanceToConvexPolygon(footprint, Eigen::Vector2d(x, y));
      if (d >= 0.5 && d <= reach) heights.push_back(ground_.Height(x, y));
    }
  }
  if (heights.empty()) {
    for (const Eigen::Vector2d& p : footprint) heights.push_back(ground_.Height(p.x(), p.y()));
  }
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  return heights[heights.size() / 2];
}

bool Layout::IsFree(const Eigen::Vector2d& centre, double radius, bool debris) const {
  if (!Inside(centre.x(), centre.y(), radius)) return false;
  for (const auto& r : reserved_) {
    if ((r.hard || !debris) && r.box.exteriorDistance(centre) < radius) return false;
  }
  return true;
}

}  // namespace lander::worlds
