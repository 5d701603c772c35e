#include "autonomy/perception/site_map_options.h"

#include "core/validation.h"

namespace lander::perception {

std::string SiteMapOptions::Validate() const {
  if (!IsPositive(dedup_distance))
    return FieldError("dedup_distance", dedup_distance, "must be > 0");
  if (!IsPositive(cluster_distance))
    return FieldError("cluster_distance", cluster_distance, "must be > 0");
  if (!(dedup_distance <= cluster_distance))
    return FieldError("dedup_distance", dedup_distance, "must be <= cluster_distance");
  if (!IsPositive(cluster_dz)) return FieldError("cluster_dz", cluster_dz, "must be > 0");
  if (min_members < 1) return FieldError("min_members", min_members, "must be >= 1");
  if (!IsNonNegative(centroid_tolerance))
    return FieldError("centroid_tolerance", centroid_tolerance, "must be >= 0");
  if (!IsNonNegative(snap_radius)) return FieldError("snap_radius", snap_radius, "must be >= 0");
  if (min_views < 1 || min_views > 1000) {
    return FieldError("min_views", min_views, "must be in [1, 1000] frames");
  }
  if (!IsNonNegative(depth_tolerance)) {
    return FieldError("depth_tolerance", depth_tolerance, "must be >= 0 m");
  }
  if (!IsNonNegative(depth_tolerance_ratio)) {
    return FieldError("depth_tolerance_ratio", depth_tolerance_ratio, "must be >= 0");
  }
  return "";
}

}  // namespace lander::perception
