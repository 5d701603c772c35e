#pragma once

#include <string>

namespace lander::perception {

// the global list of dense sites and its clustering into sparse landing sites (paper section
// III-B, "Clustering of Landing Sites"); defaults are the simulation preset of DESIGN.md
struct SiteMapOptions {
  // a dense site is added only if no listed site lies within this 3D distance (k-d tree query).
  // keep it below cluster_distance / 2: a maximal set at spacing d has gaps up to 2 d, and single
  // linkage must bridge them for one flat region to stay one cluster
  double dedup_distance = 0.20;  // m, > 0, <= cluster_distance

  // agglomerative clustering (single linkage): two sites join when they are within
  // cluster_distance horizontally AND within cluster_dz vertically (paper: 0.50 m / 0.01 m)
  double cluster_distance = 0.50;  // m, > 0
  double cluster_dz = 0.01;        // m, > 0
  int min_members = 1;             // smaller clusters are not reported

  // a final site must be a spot that passed the per-pixel tests. the centroid is the site only if
  // a member lies within centroid_tolerance of it: members sample the passing pixels at
  // dedup_distance, so such a centroid lies inside the detected ground (a hole smaller than that
  // is smaller than any footprint). otherwise (a cluster that is not convex: an L, a ring) the
  // site snaps to the best-scoring member within snap_radius of the member nearest the centroid.
  // 0 always lands on a member
  double centroid_tolerance = 0.20;  // m, >= 0
  double snap_radius = 0.25;         // m, >= 0

  // evidence over frames (SiteMap::Observe): single frames of noisy depth cannot resolve 10-20 cm
  // debris, so a listed site is offered to the clustering (and so to the mission) only once the
  // last min_views frames that judged it all found it safe, and a view that finds it unsafe
  // withdraws it (until min_views safe views in a row confirm it again). min_views 1 with
  // withdraw_unsafe false offers every listed site, as the paper's single-frame list
  int min_views = 3;            // >= 1
  bool withdraw_unsafe = true;  // an unsafe view withdraws a confirmed site
  // a frame judges a listed site only where the depth at the site's pixel agrees with the site's
  // own depth to within depth_tolerance + depth_tolerance_ratio * depth: nearer, something
  // stands in front of it
  double depth_tolerance = 0.15;        // m, >= 0
  double depth_tolerance_ratio = 0.03;  // >= 0

  std::string Validate() const;
};

}  // namespace lander::perception
