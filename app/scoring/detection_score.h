#pragma once

#include <string>
#include <vector>

#include "app/scoring/scoring_status.h"
#include "app/scoring/seen_mask.h"
#include "autonomy/perception/evaluation.h"
#include "autonomy/perception/site_map.h"

namespace lander::scoring {

// how well the final landing sites of one run match the ground truth
struct DetectionScore {
  ScoringStatus status = ScoringStatus::kOk;
  std::string message;  // the offending input when not ok

  // perception::EvaluateSites on the truth restricted to the seen cells: precision = safe_sites /
  // sites, recall = regions_with_site / safe_regions (NaN when there is nothing to count: no
  // sites say nothing of precision, no safe region covered says nothing of recall)
  perception::SiteEvaluation evaluation;
  double precision = 0.0;  // = evaluation.precision
  double recall = 0.0;     // = evaluation.recall

  int sites_off_grid = 0;  // sites outside the grid: counted as not safe

  int seen_cells = 0;
  int safe_cells = 0;       // in the whole grid
  int seen_safe_cells = 0;  // seen and safe
  double cell_area = 0.0;   // m^2 of one cell
};

// scores `sites` against `truth` (its own seen mask is replaced by `seen`, which must be on the
// same grid); footprint_radius in m (> 0), the vehicle's (never a detector option, so the score
// cannot be eased from the autonomy). bad input gives kInvalidInput and a message
DetectionScore ScoreDetection(const std::vector<perception::LandingSite>& sites,
                              const perception::SafetyGrid& truth, const SeenMask& seen,
                              double footprint_radius);

}  // namespace lander::scoring
