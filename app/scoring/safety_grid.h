#pragma once

#include "autonomy/perception/evaluation.h"
#include "worlds/ground_truth.h"

namespace lander::scoring {

// the ground-truth safety map as perception scores against it. worlds/ rasters have row 0 at
// the northern edge (an image seen from above); perception's SafetyGrid has row 0 at the lowest
// y: the rows are flipped here, once. `seen` is left empty (all seen)
perception::SafetyGrid SafetyGridFromTruth(const worlds::GroundTruth& truth);

// the ground-truth surface height on that same grid (CV_32F m, rows flipped alike; NaN where
// there is no surface): what SeenMask projects into the camera
cv::Mat HeightGridFromTruth(const worlds::GroundTruth& truth);

}  // namespace lander::scoring
