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
  std::vector<int> parent;  // union-find over sites: single linkage, maintained as sites arrive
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
  // a hair above the squared thresholds so a pair exactly cluster_distance apart links
  const double horizontal2 = options_.cluster_distance * options_.cluster_distance * (1.0 + 1e-9);
  const double link_radius2 =
      (horizontal2 + options_.cluster_dz * options_.cluster_dz) * (1.0 + 1e-9);
  nanoflann::SearchParams params;
  params.sorted = false;
  std::vector<GlobalSite>& sites = index_->sites;
  for (const DenseSite& d : dense) {
    NearestWithin nearest(radius2);
    index_->tree.findNeighbors(nearest, d.p_W.data(), nanoflann::SearchParams());
    if (nearest.found()) {
      ++sites[nearest.index()].observations;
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
    // link it to every site within the clustering thresholds. single linkage never unlinks, so
    // the clusters after each insert are exactly the threshold cut of the agglomerative
    // dendrogram of the whole list; Cluster() then only aggregates
    nanoflann::RadiusResultSet<double, size_t> links(link_radius2, index_->found);
    index_->tree.findNeighbors(links, d.p_W.data(), params);
    for (const auto& [j, dist2] : index_->found) {
      const GlobalSite& other = sites[j];
      if ((other.p_W.head<2>() - s.p_W.head<2>()).squaredNorm() <= horizontal2 &&
          std::abs(other.p_W.z() - s.p_W.z()) <= options_.cluster_dz)
        Union(index_->parent, s.id, static_cast<int>(j));
    }
    index_->tree.addPoints(sites.size() - 1, sites.size() - 1);
    ++result.added;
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
  std::vector<int>& parent = index_->parent;
  // members of each root, in id order (a counting sort: roots are ids)
  std::vector<int> root_of(static_cast<size_t>(n)), start(static_cast<size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) ++start[(root_of[i] = Find(parent, i)) + 1];
  for (int i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<int> order(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) order[start[root_of[i]]++] = i;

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
        score += m.score;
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
