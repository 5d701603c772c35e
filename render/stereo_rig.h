#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "autonomy/msgs/stereo_frame.h"
#include "core/random_stream.h"
#include "render/camera_renderer.h"
#include "render/depth_mode.h"
#include "render/depth_noise.h"
#include "render/image_noise.h"
#include "render/render_options.h"
#include "render/render_status.h"
#include "render/stereo_matcher.h"
#include "sim/camera_options.h"

namespace lander::render {

// what the rig does with the pair it renders
struct StereoRigOptions {
  DepthMode depth_mode = DepthMode::kGroundTruth;
  double d_min = 0.05;           // m, nearest valid depth (paper)
  double d_max = 20.0;           // m, farthest valid depth (paper)
  DepthNoiseOptions noise;       // gt_noise only
  StereoMatcherOptions matcher;  // stereo only
  RenderOptions render;          // how the colour views are drawn
  // the sensors' photometric noise on every colour view, before stereo matching and VO
  ImageNoiseOptions image_noise;
  // render the right view in the gt modes too; off when nothing downstream reads it (the
  // stereo mode always renders it: its depth is matched from the pair). frame.right is empty
  // when it is not rendered
  bool right_view = true;

  // "" when valid, else the offending field with its path, e.g. "matcher.block_size = 4: ..."
  std::string Validate() const;
};

// one frame, or why there is none
struct StereoRenderResult {
  RenderResult status;
  msgs::StereoFrame frame;
};

// the vehicle's downward stereo pair (cameras and sites sim::mjcf_names::kStereoLeft / Right of
// a model built by sim::BuildMjcf): renders the views at the pose in mjData and gives depth by
// the chosen mode. intrinsics, baseline and T_B_C are read from the model once, and checked to
// be a rectified pair.
class StereoRig {
 public:
  // `camera` is what the model was built with; `seed` is the scenario seed (the depth noise
  // draws from the stream "render.depth_noise", the image noise from "render.image_noise").
  // throws std::invalid_argument for invalid options,
  // std::runtime_error when the model has no such rig or it is not rectified
  StereoRig(const mjModel* model, const sim::StereoCameraOptions& camera,
            const StereoRigOptions& options, uint64_t seed);

  // renders the frame at the kinematics in `data` (as of its last mj_forward / mj_step1),
  // stamped with sim time t (s). data is not changed except mujoco's scratch stack
  StereoRenderResult Render(mjData* data, double t);

  const msgs::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  double baseline() const { return baseline_; }
  const Eigen::Isometry3d& T_B_C() const { return T_B_C_; }
  const StereoRigOptions& options() const { return options_; }
  CameraRenderer& renderer() { return renderer_; }

 private:
  StereoRigOptions options_;
  CameraRenderer renderer_;
  int left_camera_;
  int right_camera_;
  msgs::CameraIntrinsics intrinsics_;
  double baseline_ = 0.0;
  Eigen::Isometry3d T_B_C_ = Eigen::Isometry3d::Identity();
  StereoMatcher matcher_;
  RandomStream noise_stream_;
  RandomStream image_noise_stream_;
};

}  // namespace lander::render
