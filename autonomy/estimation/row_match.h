#pragma once

#include <opencv2/core/mat.hpp>

namespace lander::estimation {

// how a left-image point is found in the right image of a rectified pair
struct RowMatchOptions {
  int min_disparity = 1;    // px, smallest whole disparity searched
  int max_disparity = 64;   // px, largest whole disparity searched
  double uniqueness = 0.9;  // the best cost must be below this share of the best one that is
                            // not its neighbour (repetitive texture would give two minima)
  double max_mean_difference = 25.0;  // grey levels per pixel of the best patch (occlusion)
};

// the sub-pixel disparity of the 11 x 11 patch around left pixel (u, v): sum of absolute
// differences slid along the same row of the right image, then a parabola through the best
// whole disparity and its neighbours, as ORB-SLAM2 refines its stereo matches. both images are
// CV_8UC1 of one size. returns a negative value when the patch leaves the image, the minimum
// lies on the border of the search, or it is not unique or not similar enough
double MatchAlongRow(const cv::Mat& left, const cv::Mat& right, int u, int v,
                     const RowMatchOptions& options);

}  // namespace lander::estimation
