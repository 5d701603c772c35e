#pragma once

#include <mujoco/mujoco.h>

#include <opencv2/core/mat.hpp>
#include <vector>

#include "render/depth_buffer.h"
#include "render/osmesa_context.h"
#include "render/render_options.h"
#include "render/render_status.h"

namespace lander::render {

// draws the cameras of one loaded model off-screen. owns its osmesa context and mujoco's render
// context (textures and meshes of that model uploaded), scene and visual options; each call
// makes its own context current, so several renderers can take turns in one thread.
class CameraRenderer {
 public:
  // width x height must fit the model's off-screen buffer (<visual><global offwidth offheight>).
  // throws std::invalid_argument for bad options or sizes, std::runtime_error when the gl
  // context cannot be made
  CameraRenderer(const mjModel* model, int width, int height, const RenderOptions& options = {});
  ~CameraRenderer();

  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  // id of a named camera of the model; throws std::runtime_error when there is none
  int CameraId(const char* name) const;

  // renders camera `camera` at the kinematics held in data (positions from the last
  // mj_forward / mj_step1). bgr: CV_8UC3, depth: CV_32F planar metres with NaN where nothing
  // was drawn; both rows top-down, newly allocated; either may be null. data is not changed
  // except mujoco's scratch stack
  RenderResult Render(mjData* data, int camera, cv::Mat* bgr, cv::Mat* depth);

  int width() const { return width_; }
  int height() const { return height_; }
  DepthPlanes planes() const { return planes_; }
  const mjModel* model() const { return model_; }

 private:
  void SetFlags(bool colour);
  RenderResult Draw(cv::Mat* bgr, cv::Mat* depth);

  const mjModel* model_;
  int width_;
  int height_;
  RenderOptions options_;
  DepthPlanes planes_;
  OsMesaContext gl_;
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;
  std::vector<unsigned char> rgb_;  // read-back buffers, rows bottom-up
  std::vector<float> zbuffer_;
};

}  // namespace lander::render
