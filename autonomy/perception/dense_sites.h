#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "autonomy/perception/cell_table.h"
#include "autonomy/perception/frame.h"

namespace lander::perception {

struct DenseSiteInputs {
  const cv::Mat* decision;  // J, NaN where invalid
  const cv::Mat* depth;     // m, NaN where invalid
  const cv::Mat* j_fl;      // px, distance to the nearest edge (before normalisation)
  const cv::Mat* cos_tilt;  // cos(theta) in the world frame
  const cv::Mat* points;    // camera-centred, world-oriented (BackProjectToWorld)
  const cv::Mat* du;        // averaged gradients, for the normal of each kept site
  const cv::Mat* dv;
  Eigen::Vector3d camera_p_W = Eigen::Vector3d::Zero();
  double threshold = 0.72;        // J must be strictly above it
  double focal_px = 1.0;          // px, the larger of fx, fy (conservative footprint)
  double footprint_radius = 0.5;  // m, R
  float min_cos_tilt = -2.0f;     // cos(theta_th) when steeper pixels are rejected, else -2
  double cell_size = 0.25;        // m, one dense site per world cell
};

// the dense candidate detection (paper section III-B): a pixel is a candidate when its depth is
// valid, J > threshold, it is not steeper than theta_th (when asked), and the vehicle's footprint
// projected at its depth (pinhole: r = f R / D px) fits both inside the edge-free disc J_FL and
// inside the image (the distance to the first pixel outside the frame, where nothing is known).
// candidates are then thinned to the one nearest each world cell's centre. writes
// candidate_mask (CV_8U) and returns the number of candidate pixels. with verdicts, each pixel's
// verdict too, on the geometry alone wherever the footprint fits the view: safe (with its J)
// where no edge lies within the footprint and the pixel is not steeper than theta_th (when
// rejected), unsafe otherwise; unjudged outside the view or without depth. J decides where a new
// site is made, never whether a known one is safe: it weighs in the energy to fly there and is
// normalised per frame, so a site below the threshold in a frame that also sees open street is
// "less preferred from here", not "unsafe"
int ExtractDenseSites(const DenseSiteInputs& in, CellTable& cells, cv::Mat& candidate_mask,
                      std::vector<DenseSite>& sites, PixelVerdicts* verdicts = nullptr);

}  // namespace lander::perception
