#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "autonomy/msgs/stereo_frame.h"
#include "autonomy/perception/stage_timer.h"

namespace lander::perception {

// what a detector sees of one camera frame
struct FrameInput {
  // planar depth along z_C (m), CV_32FC1, NaN where invalid, rows top-down
  cv::Mat depth;
  msgs::CameraIntrinsics intrinsics;  // width/height 0 means "the depth image's size"
  // camera pose at capture: p_W = T_W_C * p_C (C is the OpenCV optical frame, W is ENU)
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  Eigen::Vector3d vehicle_p_W = Eigen::Vector3d::Zero();  // m, where energy is measured from
  double footprint_radius = 0.5;                          // m, the vehicle's radius
};

// one candidate landing spot of a frame, already in the world frame
struct DenseSite {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();        // m
  Eigen::Vector3f normal_W = Eigen::Vector3f::UnitZ();  // unit surface normal, towards the camera
  cv::Point2f pixel;                                    // px, (u, v) in the frame it came from
  float score = 0.0f;                                   // the decision map J there, [0, 1]
  float slope_deg = 0.0f;                               // angle of the normal from +z_W
  float clearance = 0.0f;  // m, free radius around it on the surface (distance to an edge)
};

// how the detector judged each pixel of a frame: the evidence the global list gathers over
// frames (SiteMap::Observe)
enum class PixelVerdict : uint8_t {
  kUnjudged = 0,  // no valid depth, the footprint leaves the view, or nothing was decided there
  kUnsafe = 1,    // the detector's safety tests reject a landing there (an edge within the
                  // footprint, too steep; for PX4 no landable patch about it)
  kSafe = 2,      // a candidate: every test passed
};
struct PixelVerdicts {
  cv::Mat verdict;  // CV_8U PixelVerdict per pixel; empty when the detector gives none
  cv::Mat score;    // CV_32F, the detector's score where kSafe (J for the paper's), NaN elsewhere
};

enum class FrameStatus {
  kOk,             // ran; the site list may still be empty
  kNoValidDepth,   // no pixel has depth inside [min_depth, max_depth]: no sites
  kImageTooSmall,  // smaller than the normal window: no sites
  kInvalidInput,   // wrong pixel type, bad intrinsics, non-finite pose or footprint: see message
};
const char* ToString(FrameStatus status);

// a named per-pixel (or per-cell) map for display and tests, CV_32F, NaN where undefined
struct Layer {
  std::string name;
  cv::Mat map;
  bool image_aligned = true;  // false for maps on another grid (the PX4 cells)
};

struct FrameResult {
  FrameStatus status = FrameStatus::kOk;
  std::string message;
  std::vector<DenseSite> dense;  // candidates, one per world cell, in pixel raster order
  PixelVerdicts verdicts;        // every pixel's verdict (copies: they outlive the next frame)
  int valid_pixels = 0;          // pixels with depth in range
  // px, side of the box the depth was averaged over for normals and edges (1: none, exact depth;
  // the paper detector on noisy depth, see surface_scale.h), and the slope noise it measured
  int smoothing_box = 1;
  int edge_box = 1;              // px, side of the box of the bumps and steps test there (1: none)
  float slope_noise_deg = 0.0f;  // deg, 1-sigma, at smoothing_box
  float raw_slope_noise_deg = 0.0f;  // deg, 1-sigma, on the depth as it came
  int candidate_pixels = 0;          // pixels that passed every per-pixel test
  // filled only when the detector's keep_layers option is set (they are copies)
  std::vector<Layer> layers;
  cv::Mat candidate_mask;  // CV_8U, 255 where a pixel passed; only with keep_layers
  StageTimes timing;

  const Layer* FindLayer(const std::string& name) const;
};

}  // namespace lander::perception
