#pragma once

#include <opencv2/core/mat.hpp>

#include "autonomy/perception/frame.h"
#include "autonomy/perception/site_pipeline.h"

namespace lander::run {

// a float map as a colour image like the paper's figures: red high, blue low, black undefined;
// a coarse grid (not image aligned) is blown up to 8 px a cell (as `lander detect` writes them)
cv::Mat Colourise(const cv::Mat& map, bool image_aligned);

// the depth as grey (near bright) with the dense sites as dots and the final sites as circles of
// the vehicle's projected size, labelled with their ids (the paper's figure 5, right)
cv::Mat DrawSites(const cv::Mat& depth, const perception::FrameInput& in,
                  const perception::PipelineResult& result);

}  // namespace lander::run
