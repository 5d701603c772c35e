#include "autonomy/mapping/occupancy_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

#include "core/validation.h"

namespace lander::mapping {

std::string OccupancyMapOptions::Validate() const {
  if (!IsPositive(resolution)) return FieldError("resolution", resolution, "must be > 0");
  if (!IsPositive(min_range)) return FieldError("min_range", min_range, "must be > 0");
  if (!IsPositive(max_range) || max_range <= min_range) {
    return FieldError("max_range", max_range, "must be > min_range");
  }
  if (pixel_stride < 1) return FieldError("pixel_stride", pixel_stride, "must be >= 1");
  if (!(probability_hit > 0.5 && probability_hit < 1.0)) {
    return FieldError("probability_hit", probability_hit, "must be in (0.5, 1)");
  }
  if (!(probability_miss > 0.0 && probability_miss < 0.5)) {
    return FieldError("probability_miss", probability_miss, "must be in (0, 0.5)");
  }
  if (!(clamp_min > 0.0 && clamp_min < 0.5))
    return FieldError("clamp_min", clamp_min, "must be in (0, 0.5)");
  if (!(clamp_max > 0.5 && clamp_max < 1.0))
    return FieldError("clamp_max", clamp_max, "must be in (0.5, 1)");
  return "";
}

OccupancyMap::OccupancyMap(const OccupancyMapOptions& options) : options_(options) {
  ValidOrThrow(options, "OccupancyMapOptions");
  tree_ = std::make_unique<octomap::OcTree>(options.resolution);
  tree_->setProbHit(options.probability_hit);
  tree_->setProbMiss(options.probability_miss);
  tree_->setClampingThresMin(options.clamp_min);
  tree_->setClampingThresMax(options.clamp_max);
}

int OccupancyMap::Insert(const cv::Mat& depth, const msgs::CameraIntrinsics& K,
                         const Eigen::Isometry3d& T_W_C) {
  if (depth.empty() || depth.type() != CV_32F) return 0;
  octomap::Pointcloud cloud;
  const int stride = options_.pixel_stride;
  for (int v = 0; v < depth.rows; v += stride) {
    const float* row = depth.ptr<float>(v);
    for (int u = 0; u < depth.cols; u += stride) {
      const double z = row[u];
      if (!std::isfinite(z) || z < options_.min_range) continue;
      const Eigen::Vector3d p_C((u - K.cx) * z / K.fx, (v - K.cy) * z / K.fy, z);
      const Eigen::Vector3d p_W = T_W_C * p_C;
      cloud.push_back(static_cast<float>(p_W.x()), static_cast<float>(p_W.y()),
                      static_cast<float>(p_W.z()));
    }
  }
  const Eigen::Vector3d origin = T_W_C.translation();
  // points beyond max_range mark free space up to max_range and no obstacle (octomap's maxrange).
  // rays go to the exact points, not to their leaf centres (discretize): a ray to the centre of
  // a leaf it hit on a grazing side face cuts through the solid behind that face and frees
  // leaves inside it (seen on a car body in the survey test)
  tree_->insertPointCloud(cloud, octomap::point3d(origin.x(), origin.y(), origin.z()),
                          options_.max_range,
                          /*lazy_eval=*/false, /*discretize=*/false);
  return static_cast<int>(cloud.size());
}

Occupancy OccupancyMap::At(const Eigen::Vector3d& p_W) const {
  const octomap::OcTreeNode* node = tree_->search(p_W.x(), p_W.y(), p_W.z());
  if (node == nullptr) return Occupancy::kUnknown;
  return tree_->isNodeOccupied(node) ? Occupancy::kOccupied : Occupancy::kFree;
}

bool OccupancyMap::IsClear(const Eigen::Vector3d& p_W, double radius, bool unknown_is_free) const {
  const double r = options_.resolution;
  const int n = static_cast<int>(std::ceil(radius / r));
  // every leaf centre within radius plus half a leaf diagonal could overlap the sphere
  const double reach = radius + 0.5 * std::sqrt(3.0) * r;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      for (int k = -n; k <= n; ++k) {
        const Eigen::Vector3d q = p_W + r * Eigen::Vector3d(i, j, k);
        if ((q - p_W).norm() > reach) continue;
        const Occupancy o = At(q);
        if (o == Occupancy::kOccupied || (o == Occupancy::kUnknown && !unknown_is_free))
          return false;
      }
    }
  }
  return true;
}

double OccupancyMap::SurfaceHeight(const Eigen::Vector3d& centre_W, double r_in, double r_out,
                                   double quantile) const {
  const double res = options_.resolution;
  // columns of finest leaves, keyed by their indices; a coarser leaf covers several
  std::map<std::pair<int64_t, int64_t>, double> tops;
  const octomap::point3d lo(static_cast<float>(centre_W.x() - r_out),
                            static_cast<float>(centre_W.y() - r_out), -1000.0f);
  const octomap::point3d hi(static_cast<float>(centre_W.x() + r_out),
                            static_cast<float>(centre_W.y() + r_out), 1000.0f);
  for (auto it = tree_->begin_leafs_bbx(lo, hi), end = tree_->end_leafs_bbx(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    // the middle of the leaf: the surface lies anywhere in it, so the middle is off by at most
    // half a leaf either way (its top would be high by up to a whole leaf)
    const double size = it.getSize(), top = it.getZ();
    const int n = std::max(1, static_cast<int>(std::lround(size / res)));
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const double x = it.getX() - 0.5 * size + (a + 0.5) * res;
        const double y = it.getY() - 0.5 * size + (b + 0.5) * res;
        const double d = std::hypot(x - centre_W.x(), y - centre_W.y());
        if (d < r_in || d > r_out) continue;
        const std::pair<int64_t, int64_t> key(static_cast<int64_t>(std::floor(x / res)),
                                              static_cast<int64_t>(std::floor(y / res)));
        auto [at, inserted] = tops.emplace(key, top);
        if (!inserted) at->second = std::max(at->second, top);
      }
    }
  }
  if (tops.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> z;
  z.reserve(tops.size());
  for (const auto& [key, top] : tops) z.push_back(top);
  const size_t k = std::min(z.size() - 1, static_cast<size_t>(std::clamp(quantile, 0.0, 1.0) *
                                                              static_cast<double>(z.size() - 1)));
  std::nth_element(z.begin(), z.begin() + static_cast<long>(k), z.end());
  return z[k];
}

void OccupancyMap::Save(const std::string& path) const {
  if (!tree_->writeBinaryConst(path)) throw std::runtime_error(path + ": cannot write the octomap");
}

}  // namespace lander::mapping
