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

  std::string Validate() const;
};

}  // namespace lander::perception
