#include "autonomy/mission/site_selection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lander::mission {
namespace {

std::string Format(const char* format, double value) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

template <typename Cost>
std::vector<RankedSite> RankBy(const std::vector<perception::LandingSite>& sites,
                               const std::set<int>& tried, Cost cost) {
  std::vector<RankedSite> ranked;
  for (const perception::LandingSite& site : sites) {
    if (tried.count(site.id)) continue;
    RankedSite r;
    r.site = site;
    if (!cost(site, &r)) continue;
    ranked.push_back(std::move(r));
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const RankedSite& a, const RankedSite& b) {
    if (a.cost != b.cost) return a.cost < b.cost;
    return a.site.id < b.site.id;
  });
  return ranked;
}

}  // namespace

std::vector<RankedSite> RankNearPoint(const std::vector<perception::LandingSite>& sites,
                                      const Eigen::Vector3d& point_W, const std::set<int>& tried) {
  return RankBy(sites, tried, [&](const perception::LandingSite& s, RankedSite* r) {
    r->cost = (s.p_W - point_W).head<2>().norm();
    r->why = Format("%.2f m from the operator's point", r->cost);
    return true;
  });
}

std::vector<RankedSite> RankByEnergy(const std::vector<perception::LandingSite>& sites,
                                     const Eigen::Vector3d& p_W, const EnergyModelOptions& energy,
                                     double power_W, const std::set<int>& tried) {
  return RankBy(sites, tried, [&](const perception::LandingSite& s, RankedSite* r) {
    r->cost = EnergyToReach(energy, power_W, p_W, s.p_W);
    r->why = Format("%.0f J to reach", r->cost) + Format(" at %.0f W", power_W);
    return true;
  });
}

std::vector<RankedSite> RankNearStation(const std::vector<perception::LandingSite>& sites,
                                        const Eigen::Vector3d& station_W,
                                        const std::set<int>& tried) {
  return RankBy(sites, tried, [&](const perception::LandingSite& s, RankedSite* r) {
    r->cost = (s.p_W - station_W).norm();
    r->why = Format("%.2f m from the remote station", r->cost);
    return true;
  });
}

std::vector<RankedSite> RankOnStructure(const std::vector<perception::LandingSite>& sites,
                                        const Eigen::Vector3d& centre_W, double radius,
                                        double ground_z, double band, const std::set<int>& tried) {
  struct Key {
    double band, score, distance;
    int id;
  };
  std::vector<std::pair<Key, RankedSite>> keyed;
  for (const perception::LandingSite& site : sites) {
    if (tried.count(site.id)) continue;
    const double distance = (site.p_W - centre_W).head<2>().norm();
    if (distance > radius) continue;
    const double height = site.p_W.z() - ground_z;
    RankedSite r;
    r.site = site;
    r.cost = -height;
    r.why = Format("%.2f m above the street", height) + Format(", score %.3f", site.mean_score) +
            Format(", %.2f m from the structure's centre", distance);
    keyed.push_back({{std::floor(height / band), site.mean_score, distance, site.id}, std::move(r)});
  }
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
    const Key &x = a.first, &y = b.first;
    if (x.band != y.band) return x.band > y.band;
    if (x.score != y.score) return x.score > y.score;
    if (x.distance != y.distance) return x.distance < y.distance;
    return x.id < y.id;
  });
  std::vector<RankedSite> ranked;
  for (auto& [key, r] : keyed) ranked.push_back(std::move(r));
  return ranked;
}

std::vector<RankedSite> RankByScore(const std::vector<perception::LandingSite>& sites,
                                    const Eigen::Vector3d& p_W, double max_distance,
                                    const std::set<int>& tried) {
  return RankBy(sites, tried, [&](const perception::LandingSite& s, RankedSite* r) {
    const double distance = (s.p_W - p_W).head<2>().norm();
    if (distance > max_distance) return false;
    r->cost = -s.mean_score;
    r->why = Format("score %.3f", s.mean_score) + Format(", %.2f m away", distance);
    return true;
  });
}

}  // namespace lander::mission
