#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <opencv2/core/types.hpp>
#include <vector>

#include "autonomy/msgs/stereo_frame.h"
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

  // the evidence of the frames that judged it (at most one view per frame)
  int safe_views = 0;     // frames that found it safe
  int unsafe_views = 0;   // frames that found it unsafe
  int safe_streak = 0;    // safe views since the last unsafe one
  int last_view = -1;     // the last frame that judged it
  bool offered = false;   // confirmed (and not withdrawn since): clustered into landing sites
  // the detector's score over its safe views: count, mean and sum of squared deviations
  // (Welford), least and greatest
  int score_count = 0;
  double score_mean = 0.0, score_m2 = 0.0;
  float score_min = 0.0f, score_max = 0.0f;
  double ScoreStdDev() const {
    return score_count > 1 ? std::sqrt(score_m2 / (score_count - 1)) : 0.0;
  }
};

// one frame as the evidence sees it: where the camera was, the depth it measured and what the
// detector made of each pixel
struct FrameView {
  const cv::Mat* depth = nullptr;  // CV_32F m, NaN invalid (the frame's own depth)
  msgs::CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  const PixelVerdicts* verdicts = nullptr;
};

struct ObserveResult {
  int judged = 0;     // listed sites this frame judged
  int safe = 0;       // of those, found safe
  int unsafe = 0;     // found unsafe
  int confirmed = 0;  // became offered
  int withdrawn = 0;  // were offered and are no longer
  Elapsed time;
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
  int offered = 0;  // dense sites given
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
  // one's observation count grows). the site it added or met counts a safe view of this frame.
  // a site that its views confirm is linked (union-find) to the offered sites within
  // cluster_distance horizontally and cluster_dz vertically, found by the same k-d tree
  InsertResult Insert(const std::vector<DenseSite>& dense, int frame);

  // the frame's view of every listed site Insert did not meet in it: projected into the image,
  // judged by the verdict at its pixel where the depth there agrees with its own (else hidden,
  // unjudged). call after Insert with the same frame number; a detector without verdicts leaves
  // the dense sites as the only evidence
  ObserveResult Observe(const FrameView& view, int frame);

  // the agglomerative clustering of the offered sites, single linkage on horizontal distance and
  // z difference: the links made as sites are confirmed are exactly the threshold cut of the
  // dendrogram of the offered sites (single linkage never unlinks), so this only groups the
  // members and reduces each cluster, O(n); after a withdrawal the links are made again
  ClusterResult Cluster() const;

  const std::vector<GlobalSite>& sites() const;
  size_t size() const { return sites().size(); }
  void Clear();
  const SiteMapOptions& options() const { return options_; }

 private:
  struct Index;
  // one frame's view of site i: counts it, confirms or withdraws it
  void View(int i, int frame, bool safe, float score, ObserveResult* result);
  // unions site i with the offered sites within the thresholds (the index is mutable state
  // behind the pointer: Cluster() relinks from a const map)
  void LinkOffered(int i) const;
  void Relink() const;  // the links of the offered sites made again (after withdrawals)

  SiteMapOptions options_;
  std::unique_ptr<Index> index_;
};

}  // namespace lander::perception
