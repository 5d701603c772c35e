#include "autonomy/mapping/occupancy_map.h"

#include <cmath>
#include <stdexcept>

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

void OccupancyMap::Save(const std::string& path) const {
  if (!tree_->writeBinaryConst(path)) throw std::runtime_error(path + ": cannot write the octomap");
}

}  // namespace lander::mapping
