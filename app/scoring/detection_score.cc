#include "app/scoring/detection_score.h"

#include <cmath>
#include <opencv2/core.hpp>

#include "core/validation.h"

namespace lander::scoring {

DetectionScore ScoreDetection(const std::vector<perception::LandingSite>& sites,
                              const perception::SafetyGrid& truth, const SeenMask& seen,
                              double footprint_radius) {
  DetectionScore score;
  const auto invalid = [&](const std::string& message) {
    score.status = ScoringStatus::kInvalidInput;
    score.message = message;
    return score;
  };
  if (std::string error = truth.Validate(); !error.empty()) return invalid("truth." + error);
  if (seen.mask().size() != truth.safe.size())
    return invalid("seen: a mask of another grid than the truth's");
  if (!IsPositive(footprint_radius))
    return invalid(FieldError("footprint_radius", footprint_radius, "must be > 0"));

  perception::SafetyGrid grid = truth;
  grid.seen = seen.mask();
  score.evaluation = perception::EvaluateSites(sites, grid, footprint_radius);
  score.precision = score.evaluation.precision;
  score.recall = score.evaluation.recall;

  for (const perception::LandingSite& s : sites) {
    const double c = std::floor((s.p_W.x() - truth.origin_W.x()) / truth.resolution);
    const double r = std::floor((s.p_W.y() - truth.origin_W.y()) / truth.resolution);
    if (!(c >= 0 && r >= 0 && c < truth.safe.cols && r < truth.safe.rows)) ++score.sites_off_grid;
  }
  const cv::Mat safe = truth.safe != 0;
  score.seen_cells = cv::countNonZero(seen.mask());
  score.safe_cells = cv::countNonZero(safe);
  score.seen_safe_cells = cv::countNonZero(safe & seen.mask());
  score.cell_area = truth.resolution * truth.resolution;
  return score;
}

}  // namespace lander::scoring
