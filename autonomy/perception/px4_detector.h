#pragma once

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "autonomy/perception/detector.h"
#include "autonomy/perception/px4_detector_options.h"

namespace lander::perception {

// the baseline: PX4-Avoidance's safe_landing_planner (SafeLandingPlanner::processPointcloud,
// isLandingPossible, Grid::combine) with the can-land hysteresis and patch test of its
// WaypointGenerator (runLoiter, evaluatePatch), behind the Detector interface.
//
// per frame: the world-frame point cloud is binned into a grid around the vehicle; each cell gets
// the online (Welford) mean and variance of z and a point count; mean and variance are low-pass
// filtered over frames (alpha); a cell is landable with enough points and a small std dev, then
// smoothed: more than min_n_land_cells landable cells and at most max_n_mean_diff_cells cells whose
// mean differs by more than mean_diff_threshold in its (2 s + 1)^2 neighbourhood (zero padded, as
// PX4). the decision is low-pass filtered again (beta) and thresholded (can_land_threshold); a
// dense site is the centre of every circular patch of radius smoothing_land_cell that is all
// landable. differences from PX4, all documented in the options: the grid is snapped to whole
// cells and its history shifts with the vehicle (PX4 indexes history by cell and assumes a hover),
// and warm_start.
// timing stages: binning, filter, landability, hysteresis, sites.
class Px4Detector final : public Detector {
 public:
  // throws std::invalid_argument when options.Validate() fails
  explicit Px4Detector(const Px4DetectorOptions& options = {});

  std::string_view Name() const override { return "px4"; }
  FrameResult Detect(const FrameInput& input) override;
  void Reset() override;
  const Px4DetectorOptions& options() const { return options_; }
  int cells() const { return n_; }

 private:
  void AnchorGrid(const Eigen::Vector3d& vehicle_p_W);
  void ShiftHistory(int dx, int dy);
  int BinPointCloud(const FrameInput& input);
  void FilterOverFrames();
  void DecideLandable();
  void ApplyHysteresis();
  void FindLandablePatches(const FrameInput& input, std::vector<DenseSite>& dense);
  // per pixel: safe where its cell is a landable patch's centre, unsafe where its cell had
  // enough points this frame and is not, unjudged elsewhere
  PixelVerdicts JudgePixels(const FrameInput& input) const;
  void KeepLayers(FrameResult& result) const;
  size_t At(int i, int j) const { return static_cast<size_t>(i) * n_ + j; }

  Px4DetectorOptions options_;
  int n_ = 0;  // cells a side
  bool anchored_ = false;
  int64_t origin_x_ = 0, origin_y_ = 0;  // world cell index of grid cell (0, 0)
  // per cell, row-major [i * n + j], i along x_W and j along y_W like PX4's grid
  std::vector<int> count_;
  std::vector<float> mean_now_, var_now_;  // this frame (Welford)
  std::vector<float> mean_, var_;          // filtered over frames
  std::vector<uint8_t> seen_;              // has filtered values (warm start)
  std::vector<uint8_t> land_;              // this frame's decision after smoothing
  std::vector<float> hysteresis_;          // filtered decision
  std::vector<uint8_t> hysteresis_seen_;
  std::vector<uint8_t> can_land_;
  std::vector<uint8_t> patch_centre_;  // this frame's dense sites, by cell
  std::vector<float> patch_score_;
  std::vector<int> pixel_cell_;        // the cell each pixel's point fell in, -1 for none
};

}  // namespace lander::perception
