#pragma once

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <string>

#include "app/scoring/scoring_status.h"
#include "autonomy/msgs/stereo_frame.h"
#include "autonomy/perception/evaluation.h"

namespace lander::scoring {

struct MarkResult {
  ScoringStatus status = ScoringStatus::kOk;
  std::string message;    // why the view was not used, naming the input
  int cells_in_view = 0;  // cells of the grid the view covers
  int new_cells = 0;      // cells this view marked for the first time
};

// the cells of a SafetyGrid the camera's view has covered, accumulated over views. a cell is
// covered when its ground-truth surface point lies inside the image and between d_min and d_max
// along the optical axis of the true camera pose: what the camera could see, whatever the depth
// a detector made of it. recall is counted over these cells, so a detector whose depth sees less
// scores lower instead of being asked about less. occlusion is not modelled: ground behind a
// wall counts as covered, which can only make recall harder
class SeenMask {
 public:
  // an empty mask on the geometry (origin, resolution, size) of `grid`, over the ground-truth
  // surface `height` (CV_32F m on the same grid, rows along +y_W; NaN where there is none)
  SeenMask(const perception::SafetyGrid& grid, cv::Mat height);

  // marks what one view covers: the camera's intrinsics, its true pose (p_W = T_W_C * p_C) and
  // its depth range in m. bad input marks nothing and says why
  MarkResult Mark(const msgs::CameraIntrinsics& intrinsics, const Eigen::Isometry3d& T_W_C,
                  double d_min, double d_max);

  const cv::Mat& mask() const { return mask_; }  // CV_8U, 255 seen, rows along +y_W
  int SeenCells() const;
  void Clear();

 private:
  Eigen::Vector2d origin_W_;
  double resolution_;
  cv::Mat height_;
  cv::Mat mask_;
};

}  // namespace lander::scoring
