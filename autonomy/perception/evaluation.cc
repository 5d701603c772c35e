#include "autonomy/perception/evaluation.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <set>
#include <stdexcept>
#include <vector>

#include "core/validation.h"

namespace lander::perception {

std::string SafetyGrid::Validate() const {
  if (!IsPositive(resolution)) return FieldError("resolution", resolution, "must be > 0");
  if (!origin_W.allFinite()) return "origin_W: must be finite";
  if (safe.empty() || safe.type() != CV_8UC1) return "safe: must be a non-empty CV_8UC1 grid";
  if (!seen.empty() && (seen.type() != CV_8UC1 || seen.size() != safe.size()))
    return "seen: must be empty or a CV_8UC1 grid the size of safe";
  return "";
}

SiteEvaluation EvaluateSites(const std::vector<LandingSite>& sites, const SafetyGrid& truth,
                             double footprint_radius) {
  if (const std::string error = truth.Validate(); !error.empty())
    throw std::invalid_argument("SafetyGrid: " + error);
  if (!IsPositive(footprint_radius))
    throw std::invalid_argument(FieldError("footprint_radius", footprint_radius, "must be > 0"));

  // cells where a footprint centred there is safe, and those of them seen
  const int r = static_cast<int>(std::ceil(footprint_radius / truth.resolution));
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
  cv::Mat safe_centres = truth.safe != 0;
  if (!truth.safe_is_footprint) {
    cv::erode(safe_centres, safe_centres, disc, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT,
              cv::Scalar(0));
  }
  // footprint safety ignores "seen": a site on safe ground the camera missed is still safe
  cv::Mat centres = safe_centres.clone();
  if (!truth.seen.empty()) centres &= truth.seen != 0;
  cv::Mat labels, stats, centroids;
  const int components = cv::connectedComponentsWithStats(centres, labels, stats, centroids, 8);
  // eroded regions are a footprint across by construction; uneroded ones must hold its area
  const double min_cells = truth.safe_is_footprint ? M_PI * footprint_radius * footprint_radius /
                                                         (truth.resolution * truth.resolution)
                                                   : 0.0;
  std::vector<bool> counts(components, false);
  int regions = 0;
  for (int label = 1; label < components; ++label) {  // 0 is the background
    counts[label] = stats.at<int>(label, cv::CC_STAT_AREA) >= min_cells;
    regions += counts[label];
  }

  SiteEvaluation eval;
  eval.sites = static_cast<int>(sites.size());
  eval.safe_regions = regions;
  std::set<int> hit;
  for (const LandingSite& s : sites) {
    const int col =
        static_cast<int>(std::floor((s.p_W.x() - truth.origin_W.x()) / truth.resolution));
    const int row =
        static_cast<int>(std::floor((s.p_W.y() - truth.origin_W.y()) / truth.resolution));
    if (row < 0 || col < 0 || row >= truth.safe.rows || col >= truth.safe.cols) continue;
    if (safe_centres.at<uint8_t>(row, col)) ++eval.safe_sites;
    if (const int label = labels.at<int>(row, col); counts[label]) hit.insert(label);
  }
  eval.regions_with_site = static_cast<int>(hit.size());
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  eval.precision = eval.sites > 0 ? static_cast<double>(eval.safe_sites) / eval.sites : kNone;
  eval.recall = regions > 0 ? static_cast<double>(eval.regions_with_site) / regions : kNone;
  return eval;
}

}  // namespace lander::perception
