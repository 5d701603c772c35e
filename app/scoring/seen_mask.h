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
  std::string message;  // why the frame was not used, naming the input
  int points = 0;       // valid depth pixels that fell on the grid
  int new_cells = 0;    // cells this frame marked for the first time
};

// the cells of a SafetyGrid the camera has seen, accumulated over frames: a cell is seen when the
// world point of a valid depth pixel falls in it (x, y only: a point on a roof marks the cell
// under the roof). when the pixels are sparser on the ground than the cells (high up, or a coarse
// grid), each frame's marks are closed over that spacing so a surface seen whole leaves no holes
class SeenMask {
 public:
  // an empty mask on the geometry (origin, resolution, size) of `grid`
  explicit SeenMask(const perception::SafetyGrid& grid);

  // marks what one frame saw: planar depth along z_C (m, CV_32FC1, NaN invalid), its intrinsics
  // (width/height 0 means the image's size) and the camera pose at capture, p_W = T_W_C * p_C.
  // bad input marks nothing and says why
  MarkResult Mark(const cv::Mat& depth, const msgs::CameraIntrinsics& intrinsics,
                  const Eigen::Isometry3d& T_W_C);

  const cv::Mat& mask() const { return mask_; }  // CV_8U, 255 seen, rows along +y_W
  int SeenCells() const;
  void Clear();

 private:
  Eigen::Vector2d origin_W_;
  double resolution_;
  cv::Mat mask_;
  cv::Mat frame_;  // this frame's marks
};

}  // namespace lander::scoring
