#pragma once

#include <opencv2/core/mat.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "autonomy/perception/cell_table.h"
#include "autonomy/perception/decision_map.h"
#include "autonomy/perception/depth_accuracy.h"
#include "autonomy/perception/detector.h"
#include "autonomy/perception/energy.h"
#include "autonomy/perception/flatness.h"
#include "autonomy/perception/paper_detector_options.h"
#include "autonomy/perception/steepness.h"
#include "autonomy/perception/surface_scale.h"

namespace lander::perception {

// the paper's landing-site detector (section III-B) on one depth frame: the costmaps J_DE, J_FL,
// J_N, J_EC, the decision map J (eq. 7), and the dense candidates after the footprint filter.
// timing stages, in the order of the paper's Table I: depth_accuracy, flatness, steepness
// (includes choosing the geometry's scale, the averaging of noisy depth and the back-projection
// to the world frame; it runs before flatness, which uses the slopes and the averaged depth),
// energy, final_map, dense_detection.
// the work buffers live in the detector and are reused by the next frame of the same size.
class PaperDetector final : public Detector {
 public:
  // throws std::invalid_argument when options.Validate() fails
  explicit PaperDetector(const PaperDetectorOptions& options = {});

  std::string_view Name() const override { return "paper"; }
  FrameResult Detect(const FrameInput& input) override;
  const PaperDetectorOptions& options() const { return options_; }

 private:
  // the depth the geometry (normals, edges, the footprint's size) comes from: the depth as it
  // came, or on noisy depth its box average (surface_scale.h)
  struct Geometry {
    const cv::Mat* depth;
    const cv::Mat* valid;
    int box = 1;  // px, side of the averaging box; 1: none
    bool smoothed() const { return box > 1; }
  };

  bool CheckInput(const FrameInput& input, FrameResult& result) const;
  Geometry ChooseGeometry(const FrameInput& input, FrameResult& result);
  void ComputeWorldSteepness(const FrameInput& input, const Geometry& geometry);
  size_t SteepnessBytes(const Geometry& geometry) const;
  FlatnessOptions FlatnessSettings(const FrameInput& input, const Geometry& geometry) const;
  Normalisation ComputeFinalMap(const DepthStats& range, const FlatnessStats& flatness,
                                const EnergyStats& energy);
  int DetectDenseSites(const FrameInput& input, const Geometry& geometry,
                       std::vector<DenseSite>& dense);
  std::string Describe(const FrameResult& result) const;
  void KeepLayers(const Normalisation& energy_score, FrameResult& result) const;

  PaperDetectorOptions options_;
  double max_slope_;    // rad, theta_th (eq. 5)
  float min_cos_tilt_;  // cos(theta_th)
  // work buffers, one per intermediate map
  cv::Mat depth_, valid_, j_de_;
  SurfaceScaleWork scale_work_;
  cv::Mat smooth_depth_, smooth_valid_, rough_;
  cv::Mat quantised_, edges_, free_space_, j_fl_;
  cv::Mat points_, du_, dv_, cos_tilt_, j_n_;
  cv::Mat j_ec_, decision_, candidates_;
  PixelVerdicts verdicts_;
  CellTable cells_;
};

}  // namespace lander::perception
