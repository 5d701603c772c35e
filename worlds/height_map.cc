#include "worlds/height_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace lander::worlds {
namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// the part of the map under the box [x0, x1] x [y0, y1] as row and column ranges
bool CellRange(const MapFrame& f, double x0, double x1, double y0, double y1, int* r0, int* r1,
               int* c0, int* c1) {
  *c0 = std::max(0, static_cast<int>(std::floor((x0 - f.x_min) / f.cell - 0.5)));
  *c1 = std::min(f.cols - 1, static_cast<int>(std::ceil((x1 - f.x_min) / f.cell - 0.5)));
  *r0 = std::max(0, static_cast<int>(std::floor((f.y_max - y1) / f.cell - 0.5)));
  *r1 = std::min(f.rows - 1, static_cast<int>(std::ceil((f.y_max - y0) / f.cell - 0.5)));
  return *c0 <= *c1 && *r0 <= *r1;
}

// a vertical ray onto an upright heightfield meets the triangle mujoco splits the cell into
// (along the diagonal (c, r) - (c + 1, r + 1)): its height there, without a general ray test
void HfieldHeights(const mjModel* m, const mjData* d, int g, const MapFrame& frame,
                   cv::Mat& height) {
  const int id = m->geom_dataid[g];
  const int nrow = m->hfield_nrow[id], ncol = m->hfield_ncol[id];
  const mjtNum* size = m->hfield_size + 4 * id;
  const float* data = m->hfield_data + m->hfield_adr[id];
  const mjtNum* p = d->geom_xpos + 3 * g;
  const mjtNum* R = d->geom_xmat + 9 * g;
  const double dx = 2 * size[0] / (ncol - 1), dy = 2 * size[1] / (nrow - 1);
  // only the cells under the field (a ground of many tiles would otherwise cost tiles x cells)
  const double hx = std::abs(R[0]) * size[0] + std::abs(R[1]) * size[1];
  const double hy = std::abs(R[3]) * size[0] + std::abs(R[4]) * size[1];
  int r0, r1, c0, c1;
  if (!CellRange(frame, p[0] - hx, p[0] + hx, p[1] - hy, p[1] + hy, &r0, &r1, &c0, &c1)) return;
  for (int r = r0; r <= r1; ++r) {
    float* row = height.ptr<float>(r);
    for (int c = c0; c <= c1; ++c) {
      const Eigen::Vector2d xy = frame.CellCentre(r, c);
      // into the geom frame (a turn about z at most)
      const double ex = xy.x() - p[0], ey = xy.y() - p[1];
      const double lx = R[0] * ex + R[3] * ey, ly = R[1] * ex + R[4] * ey;
      const double u = (lx + size[0]) / dx, v = (ly + size[1]) / dy;
      if (!(u >= 0 && v >= 0 && u <= ncol - 1 && v <= nrow - 1)) continue;
      const int cc = std::min(static_cast<int>(u), ncol - 2),
                rr = std::min(static_cast<int>(v), nrow - 2);
      const double fx = u - cc, fy = v - rr;
      auto z = [&](int i, int j) { return static_cast<double>(data[i * ncol + j]); };
      const double t = fx >= fy ? z(rr, cc) + fx * (z(rr, cc + 1) - z(rr, cc)) +
                                      fy * (z(rr + 1, cc + 1) - z(rr, cc + 1))
                                : z(rr, cc) + fy * (z(rr + 1, cc) - z(rr, cc)) +
                                      fx * (z(rr + 1, cc + 1) - z(rr + 1, cc));
      row[c] = std::max(row[c], static_cast<float>(p[2] + t * size[2]));
    }
  }
}

}  // namespace

MapFrame FrameOver(const Eigen::AlignedBox2d& area, double cell) {
  MapFrame f;
  f.cell = cell;
  f.cols = static_cast<int>(std::ceil(area.sizes().x() / cell - 1e-9));
  f.rows = static_cast<int>(std::ceil(area.sizes().y() / cell - 1e-9));
  // centred on the area, so a symmetric area gives a symmetric map
  f.x_min = area.center().x() - 0.5 * f.cols * cell;
  f.y_max = area.center().y() + 0.5 * f.rows * cell;
  return f;
}

cv::Mat RayCastHeightMap(const mjModel* m, const MapFrame& frame) {
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m));
  mj_kinematics(m, d.get());
  cv::Mat height(frame.rows, frame.cols, CV_32F,
                 cv::Scalar(-std::numeric_limits<float>::infinity()));
  const mjtNum down[3] = {0, 0, -1};

  for (int g = 0; g < m->ngeom; ++g) {
    if (m->body_weldid[m->geom_bodyid[g]] != 0) continue;                  // moves: not the world
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // visual only
    const mjtNum* p = d->geom_xpos + 3 * g;
    const mjtNum* R = d->geom_xmat + 9 * g;
    const mjtNum* s = m->geom_size + 3 * g;
    const int type = m->geom_type[g];
    // the geom's extent in x and y, and its highest point
    double hx, hy, top;
    if (type == mjGEOM_PLANE) {
      hx = hy = 1e9;
      top = p[2] + 1.0;
    } else if (type == mjGEOM_HFIELD && std::abs(R[8] - 1.0) < 1e-12) {
      HfieldHeights(m, d.get(), g, frame, height);
      continue;
    } else if (type == mjGEOM_HFIELD) {
      const mjtNum* hs = m->hfield_size + 4 * m->geom_dataid[g];
      hx = std::abs(R[0]) * hs[0] + std::abs(R[1]) * hs[1];
      hy = std::abs(R[3]) * hs[0] + std::abs(R[4]) * hs[1];
      top = p[2] + hs[2] + hs[3];
    } else if (type == mjGEOM_MESH) {
      const int mesh = m->geom_dataid[g];
      const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      top = -1e300;
      for (int i = 0; i < m->mesh_vertnum[mesh]; ++i, v += 3) {
        const double wx = p[0] + R[0] * v[0] + R[1] * v[1] + R[2] * v[2];
        const double wy = p[1] + R[3] * v[0] + R[4] * v[1] + R[5] * v[2];
        const double wz = p[2] + R[6] * v[0] + R[7] * v[1] + R[8] * v[2];
        x0 = std::min(x0, wx), x1 = std::max(x1, wx), y0 = std::min(y0, wy), y1 = std::max(y1, wy);
        top = std::max(top, wz);
      }
      hx = 0.5 * (x1 - x0), hy = 0.5 * (y1 - y0);
      const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
      int r0, r1, c0, c1;
      if (!CellRange(frame, cx - hx, cx + hx, cy - hy, cy + hy, &r0, &r1, &c0, &c1)) continue;
      for (int r = r0; r <= r1; ++r) {
        float* row = height.ptr<float>(r);
        for (int c = c0; c <= c1; ++c) {
          const Eigen::Vector2d xy = frame.CellCentre(r, c);
          const mjtNum from[3] = {xy.x(), xy.y(), top + 1.0};
          const mjtNum dist = mj_rayMesh(m, d.get(), g, from, down);
          if (dist >= 0) row[c] = std::max(row[c], static_cast<float>(top + 1.0 - dist));
        }
      }
      continue;
    } else if (type == mjGEOM_BOX) {
      hx = std::abs(R[0]) * s[0] + std::abs(R[1]) * s[1] + std::abs(R[2]) * s[2];
      hy = std::abs(R[3]) * s[0] + std::abs(R[4]) * s[1] + std::abs(R[5]) * s[2];
      top = p[2] + std::abs(R[6]) * s[0] + std::abs(R[7]) * s[1] + std::abs(R[8]) * s[2];
    } else {
      hx = hy = m->geom_rbound[g];
      top = p[2] + m->geom_rbound[g];
    }
    int r0, r1, c0, c1;
    if (!CellRange(frame, p[0] - hx, p[0] + hx, p[1] - hy, p[1] + hy, &r0, &r1, &c0, &c1)) continue;
    for (int r = r0; r <= r1; ++r) {
      float* row = height.ptr<float>(r);
      for (int c = c0; c <= c1; ++c) {
        const Eigen::Vector2d xy = frame.CellCentre(r, c);
        const mjtNum from[3] = {xy.x(), xy.y(), top + 1.0};
        const mjtNum dist = type == mjGEOM_HFIELD ? mj_rayHfield(m, d.get(), g, from, down)
                                                  : mju_rayGeom(p, R, s, from, down, type);
        if (dist >= 0) row[c] = std::max(row[c], static_cast<float>(top + 1.0 - dist));
      }
    }
  }
  // nothing under a cell: no surface there
  height.setTo(std::numeric_limits<float>::quiet_NaN(),
               height == -std::numeric_limits<float>::infinity());
  return height;
}

}  // namespace lander::worlds
