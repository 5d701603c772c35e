#include "autonomy/perception/site_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

// nanoflann 1.4 copies a bounding box before setting it (harmless); gcc's -Werror would stop on
// it (clang has no such warning)
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

#include "autonomy/perception/stage_timer.h"

namespace lander::perception {
namespace {

// nanoflann's view of the list
struct Cloud {
  const std::vector<GlobalSite>* sites;
  size_t kdtree_get_point_count() const { return sites->size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return (*sites)[i].p_W[static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                        Cloud, 3, size_t>;

// the nearest point strictly within a squared radius; ties go to the lower index
class NearestWithin {
 public:
  using DistanceType = double;
  using IndexType = size_t;
  explicit NearestWithin(double radius2) : best_(radius2) {}
  bool full() const { return true; }
  double worstDist() const { return best_; }
  bool addPoint(double dist, size_t index) {
    if (dist < best_ || (dist == best_ && found_ && index < index_)) {
      best_ = dist;
      index_ = index;
      found_ = true;
    }
    return true;
  }
  bool found() const { return found_; }
  size_t index() const { return index_; }

 private:
  double best_;
  size_t index_ = 0;
  bool found_ = false;
};

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// the smaller root wins, so a cluster's root is its oldest member
void Union(std::vector<int>& parent, int a, int b) {
  a = Find(parent, a);
  b = Find(parent, b);
  if (a < b)
    parent[b] = a;
  else if (b < a)
    parent[a] = b;
}

}  // namespace

struct SiteMap::Index {
  std::vector<GlobalSite> sites;
  // union-find over the offered sites: single linkage, maintained as sites are confirmed
  std::vector<int> parent;
  bool relink = false;  // a site was withdrawn: the links no longer match the offered sites
  Cloud cloud{&sites};
  // 2^24 points at most: the dynamic index keeps log2 of that many sub-trees
  Tree tree{3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16), size_t{1} << 24};
  std::vector<std::pair<size_t, double>> found;  // reused radius-query result
};

SiteMap::SiteMap(const SiteMapOptions& options) : options_(options) {
  if (const std::string error = options.Validate(); !error.empty())
    throw std::invalid_argument("SiteMapOptions: " + error);
  index_ = std::make_unique<Index>();
}

SiteMap::~SiteMap() = default;

const std::vector<GlobalSite>& SiteMap::sites() const { return index_->sites; }

void SiteMap::Clear() { index_ = std::make_unique<Index>(); }

InsertResult SiteMap::Insert(const std::vector<DenseSite>& dense, int frame) {
  Stopwatch watch;
  InsertResult result;
  result.offered = static_cast<int>(dense.size());
  const double radius2 = options_.dedup_distance * options_.dedup_distance;
  std::vector<GlobalSite>& sites = index_->sites;
  for (const DenseSite& d : dense) {
    NearestWithin nearest(radius2);
    index_->tree.findNeighbors(nearest, d.p_W.data(), nanoflann::SearchParams());
    if (nearest.found()) {
      ++sites[nearest.index()].observations;
      View(static_cast<int>(nearest.index()), frame, true, d.score, nullptr);
      continue;
    }
    GlobalSite s;
    s.id = static_cast<int>(sites.size());
    s.p_W = d.p_W;
    s.normal_W = d.normal_W;
    s.score = d.score;
    s.slope_deg = d.slope_deg;
    s.clearance = d.clearance;
    s.pixel = d.pixel;
    s.frame = frame;
    sites.push_back(s);
    index_->parent.push_back(s.id);
    index_->tree.addPoints(sites.size() - 1, sites.size() - 1);
    View(s.id, frame, true, d.score, nullptr);
    ++result.added;
  }
  result.time = watch.Lap();
  return result;
}

void SiteMap::View(int i, int frame, bool safe, float score, ObserveResult* result) {
  GlobalSite& s = index_->sites[i];
  if (s.last_view == frame) return;  // one view per frame
  s.last_view = frame;
  const bool was = s.offered;
  if (safe) {
    ++s.safe_views;
    ++s.safe_streak;
    if (std::isfinite(score)) {
      // Welford's running mean and squared deviations
      ++s.score_count;
      const double delta = score - s.score_mean;
      s.score_mean += delta / s.score_count;
      s.score_m2 += delta * (score - s.score_mean);
      s.score_min = s.score_count == 1 ? score : std::min(s.score_min, score);
      s.score_max = s.score_count == 1 ? score : std::max(s.score_max, score);
    }
    if (s.safe_streak >= options_.min_views) s.offered = true;
  } else {
    ++s.unsafe_views;
    s.safe_streak = 0;
    if (options_.withdraw_unsafe) s.offered = false;
  }
  if (result) {
    ++result->judged;
    ++(safe ? result->safe : result->unsafe);
  }
  if (s.offered && !was) {
    if (result) ++result->confirmed;
    if (!index_->relink) LinkOffered(i);
  } else if (was && !s.offered) {
    if (result) ++result->withdrawn;
    index_->relink = true;
  }
}

void SiteMap::LinkOffered(int i) const {
  // a hair above the squared thresholds so a pair exactly cluster_distance apart links
  const double horizontal2 = options_.cluster_distance * options_.cluster_distance * (1.0 + 1e-9);
  const double link_radius2 =
      (horizontal2 + options_.cluster_dz * options_.cluster_dz) * (1.0 + 1e-9);
  nanoflann::SearchParams params;
  params.sorted = false;
  const std::vector<GlobalSite>& sites = index_->sites;
  const GlobalSite& s = sites[i];
  // single linkage never unlinks, so with every confirmation linked to the offered sites near it
  // the clusters are exactly the threshold cut of the agglomerative dendrogram of the offered
  // sites; Cluster() then only aggregates
  nanoflann::RadiusResultSet<double, size_t> links(link_radius2, index_->found);
  index_->tree.findNeighbors(links, s.p_W.data(), params);
  for (const auto& [j, dist2] : index_->found) {
    const GlobalSite& other = sites[j];
    if (!other.offered || static_cast<int>(j) == i) continue;
    if ((other.p_W.head<2>() - s.p_W.head<2>()).squaredNorm() <= horizontal2 &&
        std::abs(other.p_W.z() - s.p_W.z()) <= options_.cluster_dz)
      Union(index_->parent, i, static_cast<int>(j));
  }
}

void SiteMap::Relink() const {
  std::vector<int>& parent = index_->parent;
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  index_->relink = false;
  for (size_t i = 0; i < index_->sites.size(); ++i) {
    if (index_->sites[i].offered) LinkOffered(static_cast<int>(i));
  }
}

ObserveResult SiteMap::Observe(const FrameView& view, int frame) {
  Stopwatch watch;
  ObserveResult result;
  if (!view.depth || !view.verdicts || view.verdicts->verdict.empty()) {
    result.time = watch.Lap();
    return result;
  }
  const cv::Mat& depth = *view.depth;
  const cv::Mat& verdict = view.verdicts->verdict;
  const cv::Mat& score = view.verdicts->score;
  const msgs::CameraIntrinsics& k = view.intrinsics;
  const Eigen::Isometry3d T_C_W = view.T_W_C.inverse();
  std::vector<GlobalSite>& sites = index_->sites;
  for (size_t i = 0; i < sites.size(); ++i) {
    if (sites[i].last_view == frame) continue;  // a dense site of this frame met it: safe
    const Eigen::Vector3d p_C = T_C_W * sites[i].p_W;
    if (!(p_C.z() > 0.0)) continue;
    const int u = static_cast<int>(std::lround(k.fx * p_C.x() / p_C.z() + k.cx));
    const int v = static_cast<int>(std::lround(k.fy * p_C.y() / p_C.z() + k.cy));
    if (u < 0 || v < 0 || u >= verdict.cols || v >= verdict.rows) continue;
    const PixelVerdict judged = static_cast<PixelVerdict>(verdict.at<uint8_t>(v, u));
    if (judged == PixelVerdict::kUnjudged) continue;
    // hidden behind something nearer (or the surface moved): this frame says nothing of it
    const float d = depth.at<float>(v, u);
    if (!(std::abs(d - p_C.z()) <=
          options_.depth_tolerance + options_.depth_tolerance_ratio * p_C.z())) {
      continue;
    }
    View(static_cast<int>(i), frame, judged == PixelVerdict::kSafe,
         judged == PixelVerdict::kSafe ? score.at<float>(v, u)
                                       : std::numeric_limits<float>::quiet_NaN(),
         &result);
  }
  result.time = watch.Lap();
  return result;
}

ClusterResult SiteMap::Cluster() const {
  Stopwatch watch;
  ClusterResult result;
  const std::vector<GlobalSite>& sites = index_->sites;
  const int n = static_cast<int>(sites.size());
  if (n == 0) {
    result.time = watch.Lap();
    return result;
  }
  if (index_->relink) Relink();
  std::vector<int>& parent = index_->parent;
  // members of each root, in id order (a counting sort: roots are ids); the sites not offered
  // belong to no cluster
  std::vector<int> root_of(static_cast<size_t>(n)), start(static_cast<size_t>(n) + 1, 0);
  int offered = 0;
  for (int i = 0; i < n; ++i) {
    if (!sites[i].offered) continue;
    ++start[(root_of[i] = Find(parent, i)) + 1];
    ++offered;
  }
  for (int i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<int> order(static_cast<size_t>(offered));
  for (int i = 0; i < n; ++i) {
    if (sites[i].offered) order[start[root_of[i]]++] = i;
  }

  for (size_t begin = 0; begin < order.size();) {
    size_t end = begin;
    while (end < order.size() && root_of[order[end]] == root_of[order[begin]]) ++end;
    const int members = static_cast<int>(end - begin);
    if (members >= options_.min_members) {
      LandingSite site;
      site.id = root_of[order[begin]];
      site.members = members;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      double score = 0.0;
      for (size_t k = begin; k < end; ++k) {
        const GlobalSite& m = sites[order[k]];
        sum += m.p_W;
        normal += m.normal_W.cast<double>();
        score += m.score_count > 0 ? m.score_mean : m.score;
      }
      site.centroid_W = sum / members;
      site.mean_score = score / members;
      site.slope_deg =
          normal.norm() > 0.0
              ? std::acos(std::clamp(normal.normalized().z(), -1.0, 1.0)) * 180.0 / M_PI
              : 90.0;

      // the member nearest the centroid (ties: the older one, by the iteration order)
      int nearest = order[begin];
      double nearest_d = std::numeric_limits<double>::infinity();
      for (size_t k = begin; k < end; ++k) {
        const double d = (sites[order[k]].p_W - site.centroid_W).norm();
        if (d < nearest_d) {
          nearest_d = d;
          nearest = order[k];
        }
      }
      int chosen = nearest;
      if (nearest_d <= options_.centroid_tolerance) {
        site.p_W = site.centroid_W;
      } else {
        // the centroid is off the detected ground (a cluster that is not convex): land on the
        // best member near it instead, ties to the one nearer the centroid, then the older one
        double best_score = -1.0, best_d = std::numeric_limits<double>::infinity();
        for (size_t k = begin; k < end; ++k) {
          const GlobalSite& m = sites[order[k]];
          if ((m.p_W - sites[nearest].p_W).norm() > options_.snap_radius) continue;
          const double d = (m.p_W - site.centroid_W).norm();
          if (m.score > best_score || (m.score == best_score && d < best_d)) {
            best_score = m.score;
            best_d = d;
            chosen = order[k];
          }
        }
        site.p_W = sites[chosen].p_W;
        site.snapped = true;
      }
      site.representative = chosen;
      site.pixel = sites[chosen].pixel;
      site.frame = sites[chosen].frame;
      result.sites.push_back(site);
    }
    begin = end;
  }
  std::sort(result.sites.begin(), result.sites.end(),
            [](const LandingSite& a, const LandingSite& b) {
              if (a.mean_score != b.mean_score) return a.mean_score > b.mean_score;
              return a.id < b.id;
            });
  // roots, bucket starts and order, and the sites reported
  result.bytes =
      static_cast<size_t>(n) * 3 * sizeof(int) + result.sites.capacity() * sizeof(LandingSite);
  result.time = watch.Lap();
  return result;
}

}  // namespace lander::perception
