#include "worlds/ground.h"

#include <algorithm>
#include <cmath>

#include "core/random_stream.h"
#include "worlds/heaps.h"

namespace lander::worlds {

Ground::Ground(std::vector<float> heights, int rows, int cols, double x0, double y0, double cell)
    : heights_(std::move(heights)), rows_(rows), cols_(cols), x0_(x0), y0_(y0), cell_(cell) {}

double Ground::Height(double x, double y) const {
  const double u = std::clamp((x - x0_) / cell_, 0.0, cols_ - 1.0);
  const double v = std::clamp((y - y0_) / cell_, 0.0, rows_ - 1.0);
  const int c = std::min(static_cast<int>(u), cols_ - 2);
  const int r = std::min(static_cast<int>(v), rows_ - 2);
  const double fx = u - c, fy = v - r;
  auto h = [&](int rr, int cc) { return static_cast<double>(heights_[rr * cols_ + cc]); };
  // mujoco splits each cell along the diagonal (c, r) - (c + 1, r + 1)
  if (fx >= fy)
    return h(r, c) + fx * (h(r, c + 1) - h(r, c)) + fy * (h(r + 1, c + 1) - h(r, c + 1));
  return h(r, c) + fy * (h(r + 1, c) - h(r, c)) + fx * (h(r + 1, c + 1) - h(r + 1, c));
}

Eigen::AlignedBox2d Ground::Area() const {
  return Eigen::AlignedBox2d(Eigen::Vector2d(x0_, y0_),
                             Eigen::Vector2d(x0_ + cell_ * (cols_ - 1), y0_ + cell_ * (rows_ - 1)));
}

namespace {

// the boundary columns (or rows) of the tiles along one axis of n samples whose sample `origin`
// (possibly between two) is at the world origin: a tile of k cells is centred on the origin and
// the others follow it outwards, the outermost cut short by the grid's edge
std::vector<int> TileCuts(int n, double origin, int k) {
  const int first = static_cast<int>(std::lround(origin - 0.5 * k));
  std::vector<int> cuts{0};
  for (int c = (first % k + k) % k; c < n - 1; c += k) {
    if (c > 0) cuts.push_back(c);
  }
  cuts.push_back(n - 1);
  return cuts;
}

}  // namespace

void Ground::AddTo(Scene& scene, const std::string& name, const std::string& material,
                   bool visible) const {
  // tiles of a whole number of texture periods, at least kTileSide and few enough: mujoco maps a
  // texture in each geom's own frame, so tiles whose centres lie a whole number of periods apart
  // carry one seamless texture (all but the outermost, cut short by the grid's edge)
  const double area = cell_ * cell_ * (rows_ - 1) * (cols_ - 1);
  const double least = std::max(kTileSide, std::sqrt(area / kMaxTiles));
  const double side = scene.texture_period * std::ceil(least / scene.texture_period);
  const int k = std::max(1, static_cast<int>(std::lround(side / cell_)));
  const std::vector<int> cut_c = TileCuts(cols_, -x0_ / cell_, k);
  const std::vector<int> cut_r = TileCuts(rows_, -y0_ / cell_, k);
  // the whole grid is also the one field that collides: mujoco 2.2.2 would test every tile
  // against every moving geom in every step, while one field costs each a box test, and near the
  // ground only the cells under it (static_bodies.h)
  const bool one_tile = cut_c.size() == 2 && cut_r.size() == 2;
  AddTile(scene, name, material, visible && one_tile, true, 0, rows_ - 1, 0, cols_ - 1);
  if (!visible || one_tile) return;
  for (size_t i = 0; i + 1 < cut_r.size(); ++i) {
    for (size_t j = 0; j + 1 < cut_c.size(); ++j) {
      AddTile(scene, name + "_" + std::to_string(i) + "_" + std::to_string(j), material, true,
              false, cut_r[i], cut_r[i + 1], cut_c[j], cut_c[j + 1]);
    }
  }
}

void Ground::AddTile(Scene& scene, const std::string& name, const std::string& material,
                     bool visible, bool collide, int r0, int r1, int c0, int c1) const {
  HfieldAsset h;
  h.name = name;
  h.nrow = r1 - r0 + 1;
  h.ncol = c1 - c0 + 1;
  h.half_x = 0.5 * cell_ * (c1 - c0);
  h.half_y = 0.5 * cell_ * (r1 - r0);
  float lo = heights_[r0 * cols_ + c0], hi = lo;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      lo = std::min(lo, heights_[r * cols_ + c]);
      hi = std::max(hi, heights_[r * cols_ + c]);
    }
  }
  // mujoco normalises the data to [0, 1] and rejects a flat field: keep the true range, and
  // for a flat one raise a single corner sample by a micrometre
  double range = static_cast<double>(hi) - lo;
  h.data.reserve(static_cast<size_t>(h.nrow) * h.ncol);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      h.data.push_back(range > 0 ? static_cast<float>((heights_[r * cols_ + c] - lo) / range)
                                 : 0.0f);
    }
  }
  if (range <= 0) {
    range = 1e-6;
    h.data[0] = 1.0f;
  }
  h.size_z = range;
  h.base_z = std::max(0.5, range);
  scene.hfields.push_back(h);

  Geom g;
  g.name = name;
  g.type = GeomType::kHfield;
  g.asset = name;
  g.pos = Eigen::Vector3d(x0_ + cell_ * c0 + h.half_x, y0_ + cell_ * r0 + h.half_y, lo);
  g.material = material;
  g.visible = visible;
  g.collide = collide;
  scene.geoms.push_back(g);
}

Ground MakeGround(const WorldSpec& spec) {
  const int cols = static_cast<int>(std::ceil(spec.size_x / spec.ground_cell)) + 1;
  const int rows = static_cast<int>(std::ceil(spec.size_y / spec.ground_cell)) + 1;
  const double cell = spec.ground_cell;
  const double x0 = -0.5 * cell * (cols - 1), y0 = -0.5 * cell * (rows - 1);
  std::vector<double> z(static_cast<size_t>(rows) * cols, 0.0);

  // mounds: smooth raised-cosine bumps of random radius and height, slightly elongated
  RandomStream rng(spec.seed, "worlds/ground/mounds");
  const int mounds =
      static_cast<int>(std::lround(spec.mound_density * spec.size_x * spec.size_y / 100.0));
  for (int k = 0; k < mounds; ++k) {
    const double cx = x0 + rng.Uniform() * spec.size_x, cy = y0 + rng.Uniform() * spec.size_y;
    const double radius =
        spec.mound_radius_min + rng.Uniform() * (spec.mound_radius_max - spec.mound_radius_min);
    const double height = spec.mound_height_max * (0.25 + 0.75 * rng.Uniform());
    const double stretch = 0.6 + 0.8 * rng.Uniform(), angle = M_PI * rng.Uniform();
    const double ca = std::cos(angle), sa = std::sin(angle);
    const double reach = radius * std::max(stretch, 1.0 / stretch);
    const int c0 = std::max(0, static_cast<int>((cx - reach - x0) / cell));
    const int c1 = std::min(cols - 1, static_cast<int>((cx + reach - x0) / cell) + 1);
    const int r0 = std::max(0, static_cast<int>((cy - reach - y0) / cell));
    const int r1 = std::min(rows - 1, static_cast<int>((cy + reach - y0) / cell) + 1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const double dx = x0 + c * cell - cx, dy = y0 + r * cell - cy;
        const double u = (ca * dx + sa * dy) / (radius * stretch);
        const double w = (-sa * dx + ca * dy) / (radius / stretch);
        const double d = std::sqrt(u * u + w * w);
        if (d < 1.0) z[r * cols + c] += height * 0.5 * (1.0 + std::cos(M_PI * d));
      }
    }
  }

  // the cores of the large heaps (their pieces come later, AddHeaps)
  for (const HeapPlan& heap : PlanHeaps(spec)) {
    const int c0 = std::max(0, static_cast<int>((heap.centre.x() - heap.radius - x0) / cell));
    const int c1 =
        std::min(cols - 1, static_cast<int>((heap.centre.x() + heap.radius - x0) / cell) + 1);
    const int r0 = std::max(0, static_cast<int>((heap.centre.y() - heap.radius - y0) / cell));
    const int r1 =
        std::min(rows - 1, static_cast<int>((heap.centre.y() + heap.radius - y0) / cell) + 1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c)
        z[r * cols + c] += heap.CoreHeight(x0 + c * cell, y0 + r * cell);
    }
  }

  // fine noise: random values on a 0.4 m lattice, bilinear between, plus per-sample jitter
  RandomStream noise(spec.seed, "worlds/ground/noise");
  const double lattice = 0.4;
  const int lc = static_cast<int>(spec.size_x / lattice) + 2,
            lr = static_cast<int>(spec.size_y / lattice) + 2;
  std::vector<double> coarse(static_cast<size_t>(lc) * lr);
  for (double& v : coarse) v = 2.0 * noise.Uniform() - 1.0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double u = c * cell / lattice, v = r * cell / lattice;
      const int i = std::min(static_cast<int>(u), lc - 2),
                j = std::min(static_cast<int>(v), lr - 2);
      const double fu = u - i, fv = v - j;
      const double n =
          (1 - fu) * (1 - fv) * coarse[j * lc + i] + fu * (1 - fv) * coarse[j * lc + i + 1] +
          (1 - fu) * fv * coarse[(j + 1) * lc + i] + fu * fv * coarse[(j + 1) * lc + i + 1];
      z[r * cols + c] += spec.ground_roughness * (0.7 * n + 0.3 * (2.0 * noise.Uniform() - 1.0));
    }
  }

  // the launch pad: exactly flat at 0, blending into the terrain over 2 m
  std::vector<float> heights(z.size());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double d = std::hypot(x0 + c * cell, y0 + r * cell) - spec.launch_pad_radius;
      const double keep = std::clamp(d / 2.0, 0.0, 1.0);
      const double blend = keep * keep * (3.0 - 2.0 * keep);
      heights[r * cols + c] = static_cast<float>(blend * z[r * cols + c]);
    }
  }
  return Ground(std::move(heights), rows, cols, x0, y0, cell);
}

}  // namespace lander::worlds
