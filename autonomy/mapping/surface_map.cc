#include "autonomy/mapping/surface_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/validation.h"

namespace lander::mapping {
namespace {

// floor division: cell -1 is in block -1
int FloorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

std::string SurfaceMapOptions::Validate() const {
  if (!IsPositive(cell_size)) return FieldError("cell_size", cell_size, "must be > 0");
  if (pixel_stride < 1) return FieldError("pixel_stride", pixel_stride, "must be >= 1");
  if (!IsPositive(min_range)) return FieldError("min_range", min_range, "must be > 0");
  if (!IsPositive(max_range) || max_range <= min_range) {
    return FieldError("max_range", max_range, "must be > min_range");
  }
  return "";
}

SurfaceMap::SurfaceMap(const SurfaceMapOptions& options)
    : options_(ValidOrThrow(options, "SurfaceMapOptions")) {}

int64_t SurfaceMap::BlockKey(int bx, int by) {
  return (static_cast<int64_t>(bx) << 32) | static_cast<int64_t>(static_cast<uint32_t>(by));
}

Eigen::Vector2i SurfaceMap::CellOf(double x, double y) const {
  return {static_cast<int>(std::floor(x / options_.cell_size)),
          static_cast<int>(std::floor(y / options_.cell_size))};
}

Eigen::Vector2d SurfaceMap::CellCentre(const Eigen::Vector2i& cell) const {
  return (cell.cast<double>().array() + 0.5) * options_.cell_size;
}

SurfaceMap::Cell* SurfaceMap::FindCell(const Eigen::Vector2i& cell, bool allocate) {
  const int bx = FloorDiv(cell.x(), kBlock), by = FloorDiv(cell.y(), kBlock);
  auto it = blocks_.find(BlockKey(bx, by));
  if (it == blocks_.end()) {
    if (!allocate) return nullptr;
    it = blocks_.emplace(BlockKey(bx, by), Block{}).first;
  }
  return &it->second.cells[(cell.y() - by * kBlock) * kBlock + (cell.x() - bx * kBlock)];
}

const SurfaceMap::Cell* SurfaceMap::FindCell(const Eigen::Vector2i& cell) const {
  return const_cast<SurfaceMap*>(this)->FindCell(cell, /*allocate=*/false);
}

int SurfaceMap::Insert(const cv::Mat& depth, const msgs::CameraIntrinsics& K,
                       const Eigen::Isometry3d& T_W_C) {
  if (depth.empty() || depth.type() != CV_32F) return 0;
  int used = 0;
  const int stride = options_.pixel_stride;
  for (int v = 0; v < depth.rows; v += stride) {
    const float* row = depth.ptr<float>(v);
    for (int u = 0; u < depth.cols; u += stride) {
      const double z = row[u];
      if (!std::isfinite(z) || z < options_.min_range || z > options_.max_range) continue;
      const Eigen::Vector3d p_W =
          T_W_C * Eigen::Vector3d((u - K.cx) * z / K.fx, (v - K.cy) * z / K.fy, z);
      Cell& cell = *FindCell(CellOf(p_W.x(), p_W.y()), /*allocate=*/true);
      if (cell.points == 0) ++cells_seen_;
      ++cell.points;
      cell.mean_z += static_cast<float>((p_W.z() - cell.mean_z) / cell.points);
      ++used;
    }
  }
  return used;
}

double SurfaceMap::TopOf(const Eigen::Vector2i& index) const {
  const Cell* cell = FindCell(index);
  return cell && cell->points > 0 ? cell->mean_z : std::numeric_limits<double>::quiet_NaN();
}

double SurfaceMap::AreaBelow(const Eigen::Vector2d& centre_W, double radius, double z) const {
  const Eigen::Vector2i lo = CellOf(centre_W.x() - radius, centre_W.y() - radius);
  const Eigen::Vector2i hi = CellOf(centre_W.x() + radius, centre_W.y() + radius);
  int cells = 0;
  // block by block: one lookup per block, not per cell
  for (int by = FloorDiv(lo.y(), kBlock); by <= FloorDiv(hi.y(), kBlock); ++by) {
    for (int bx = FloorDiv(lo.x(), kBlock); bx <= FloorDiv(hi.x(), kBlock); ++bx) {
      const auto it = blocks_.find(BlockKey(bx, by));
      if (it == blocks_.end()) continue;
      for (int row = std::max(lo.y(), by * kBlock);
           row <= std::min(hi.y(), by * kBlock + kBlock - 1); ++row) {
        for (int col = std::max(lo.x(), bx * kBlock);
             col <= std::min(hi.x(), bx * kBlock + kBlock - 1); ++col) {
          const Cell& cell = it->second.cells[(row - by * kBlock) * kBlock + (col - bx * kBlock)];
          if (cell.points == 0 || !(cell.mean_z < z)) continue;
          if ((CellCentre({col, row}) - centre_W).squaredNorm() <= radius * radius) ++cells;
        }
      }
    }
  }
  return cells * options_.cell_size * options_.cell_size;
}

std::size_t SurfaceMap::memory_bytes() const { return blocks_.size() * sizeof(Block); }

}  // namespace lander::mapping
