#pragma once

#include <Eigen/Core>
#include <set>
#include <string>
#include <vector>

#include "autonomy/mission/energy_model.h"
#include "autonomy/mission/mission_types.h"
#include "autonomy/perception/site_map.h"

namespace lander::mission {

// one site with the figure its rule ranks it by (lower is better)
struct RankedSite {
  perception::LandingSite site;
  double cost = 0.0;  // the rule's figure: m, J or -score
  std::string why;    // e.g. "1234 J to reach", "3.2 m from the remote station"
};

// the rules of the landing signals, each a ranking of the sites not yet tried (best first,
// ties by id so the order is deterministic)

// planned: horizontal distance to the operator's point (for a site id, the point is that site)
std::vector<RankedSite> RankNearPoint(const std::vector<perception::LandingSite>& sites,
                                      const Eigen::Vector3d& point_W, const std::set<int>& tried);
// low battery: the energy to reach each site from p_W at hover power power_W
std::vector<RankedSite> RankByEnergy(const std::vector<perception::LandingSite>& sites,
                                     const Eigen::Vector3d& p_W, const EnergyModelOptions& energy,
                                     double power_W, const std::set<int>& tried);
// comms loss: 3-d distance to the remote station
std::vector<RankedSite> RankNearStation(const std::vector<perception::LandingSite>& sites,
                                        const Eigen::Vector3d& station_W,
                                        const std::set<int>& tried);
// a designated structure within radius (m) of centre_W: the sites inside that circle, highest
// above the street first (ground_z, m, W; heights in bands of band m), then by mean score, then
// by horizontal distance from the centre
std::vector<RankedSite> RankOnStructure(const std::vector<perception::LandingSite>& sites,
                                        const Eigen::Vector3d& centre_W, double radius,
                                        double ground_z, double band, const std::set<int>& tried);
// best: the highest mean score among the sites within max_distance (horizontal, m) of p_W;
// max_distance infinite for all sites
std::vector<RankedSite> RankByScore(const std::vector<perception::LandingSite>& sites,
                                    const Eigen::Vector3d& p_W, double max_distance,
                                    const std::set<int>& tried);

}  // namespace lander::mission
