#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core/types.hpp>
#include <vector>

#include "autonomy/perception/frame.h"
#include "autonomy/perception/site_map_options.h"
#include "autonomy/perception/stage_timer.h"

namespace lander::perception {

// one entry of the global list: a dense site as first seen
struct GlobalSite {
  int id = 0;  // insertion order, from 0
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3f normal_W = Eigen::Vector3f::UnitZ();
  float score = 0.0f;
  float slope_deg = 0.0f;
  float clearance = 0.0f;  // m
  cv::Point2f pixel;       // in the frame it came from
  int frame = 0;           // the caller's frame number
  int observations = 1;    // 1 + the later dense sites that fell within dedup_distance of it
};

// a sparse landing site: one cluster of the global list
struct LandingSite {
  // the id of the cluster's oldest member: it stays while the cluster grows, and the older id
  // survives when two clusters merge
  int id = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();         // where to land
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();  // mean of the members (paper eq. 8)
  bool snapped = false;  // p_W is a member, because the centroid was off the detected ground
  int members = 0;
  double mean_score = 0.0;
  double slope_deg = 0.0;  // angle of the members' mean normal from +z_W
  int representative = 0;  // global id of the member nearest p_W
  cv::Point2f pixel;       // of the representative, in its frame
  int frame = 0;
};

struct InsertResult {
  int offered = 0;
  int added = 0;
  Elapsed time;
};

struct ClusterResult {
  std::vector<LandingSite> sites;  // by mean score (high first), then id: deterministic
  Elapsed time;
  size_t bytes = 0;  // working memory of the clustering
};

// the global list of dense sites backed by a nanoflann k-d tree, and its agglomerative
// clustering into sparse sites (paper section III-B)
class SiteMap {
 public:
  // throws std::invalid_argument when options.Validate() fails
  explicit SiteMap(const SiteMapOptions& options = {});
  ~SiteMap();
  SiteMap(const SiteMap&) = delete;
  SiteMap& operator=(const SiteMap&) = delete;

  // adds each dense site, in order, unless a listed one lies within dedup_distance (then that
  // one's observation count grows). each added site is linked (union-find) to the listed sites
  // within cluster_distance horizontally and cluster_dz vertically, found by the same k-d tree
  InsertResult Insert(const std::vector<DenseSite>& dense, int frame);

  // the agglomerative clustering, single linkage on horizontal distance and z difference: the
  // links made by Insert are exactly the threshold cut of the dendrogram of the whole list (single
  // linkage never unlinks), so this only groups the members and reduces each cluster; O(n)
  ClusterResult Cluster() const;

  const std::vector<GlobalSite>& sites() const;
  size_t size() const { return sites().size(); }
  void Clear();
  const SiteMapOptions& options() const { return options_; }

 private:
  struct Index;
  SiteMapOptions options_;
  std::unique_ptr<Index> index_;
};

}  // namespace lander::perception
