#include "render/camera_renderer.h"

#include <GL/gl.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/validation.h"
#include "render/frustum_cull.h"
#include "sim/mujoco_model.h"

namespace lander::render {
namespace {

int CheckedWidth(const mjModel* model, int width, int height, const RenderOptions& options) {
  if (model == nullptr) throw std::invalid_argument("renderer: no model");
  ValidOrThrow(options, "RenderOptions");
  const int off_width = model->vis.global.offwidth, off_height = model->vis.global.offheight;
  if (width < 1 || height < 1 || width > off_width || height > off_height) {
    throw std::invalid_argument("renderer: image " + std::to_string(width) + "x" +
                                std::to_string(height) + " does not fit the model's off-screen " +
                                "buffer " + std::to_string(off_width) + "x" +
                                std::to_string(off_height) + " (<visual><global offwidth>)");
  }
  return width;
}

// mjr_makeContext turns every heightfield into triangles for the gpu, a few hundred bytes a
// sample, drawn or not: a ground drawn as tiles would be held twice, once for its collision
// field. so the context is made from a view of the model in which a field that no geom of a
// shown group draws is 2 x 2 samples (the view shares every other array with the model)
struct DrawnFieldsView {
  DrawnFieldsView(const mjModel* model, const mjvOption& option)
      : view(*model),
        nrow(model->hfield_nrow, model->hfield_nrow + model->nhfield),
        ncol(model->hfield_ncol, model->hfield_ncol + model->nhfield) {
    std::vector<bool> drawn(model->nhfield, false);
    for (int g = 0; g < model->ngeom; ++g) {
      const int group = model->geom_group[g];
      if (model->geom_type[g] == mjGEOM_HFIELD && group >= 0 && group < mjNGROUP &&
          option.geomgroup[group]) {
        drawn[model->geom_dataid[g]] = true;
      }
    }
    for (int h = 0; h < model->nhfield; ++h) {
      if (!drawn[h]) nrow[h] = ncol[h] = 2;
    }
    view.hfield_nrow = nrow.data();
    view.hfield_ncol = ncol.data();
  }
  mjModel view;
  std::vector<int> nrow, ncol;
};

}  // namespace

CameraRenderer::CameraRenderer(const mjModel* model, int width, int height,
                               const RenderOptions& options)
    : model_(model),
      width_(CheckedWidth(model, width, height, options)),
      height_(height),
      options_(options),
      planes_(ModelDepthPlanes(model)),
      gl_(width, height),
      rgb_(static_cast<size_t>(width) * height * 3),
      zbuffer_(static_cast<size_t>(width) * height) {
  sim::InstallMujocoHandlers();
  if (RenderResult r = gl_.MakeCurrent(); !r.ok()) throw std::runtime_error(r.message);

  // only the physical world: no sites, frames, labels, joints or other decorations
  mjv_defaultOption(&option_);
  for (int i = 0; i < mjNVISFLAG; ++i) option_.flags[i] = 0;
  option_.flags[mjVIS_TEXTURE] = 1;
  option_.flags[mjVIS_STATIC] = 1;
  option_.flags[mjVIS_SKIN] = 1;
  option_.flags[mjVIS_TENDON] = 1;
  for (int i = 0; i < mjNGROUP; ++i) option_.sitegroup[i] = 0;
  option_.frame = mjFRAME_NONE;
  option_.label = mjLABEL_NONE;

  mjv_defaultScene(&scene_);
  mjv_makeScene(model_, &scene_, options_.max_geoms);
  mjr_defaultContext(&context_);
  // the context must be current before this: mujoco loads its gl functions from it
  DrawnFieldsView drawn(model_, option_);
  mjr_makeContext(&drawn.view, &context_, mjFONTSCALE_50);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("renderer: mujoco has no off-screen framebuffer");
  }

  if (!options_.trilinear_filtering) {
    for (int i = 0; i < context_.ntexture; ++i) {
      if (context_.textureType[i] != mjTEXTURE_2D) continue;
      glBindTexture(GL_TEXTURE_2D, context_.texture[i]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    }
  }

  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FIXED;
}

CameraRenderer::~CameraRenderer() {
  // mujoco's gl objects belong to this context: it must be current to free them
  gl_.MakeCurrent();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

int CameraRenderer::CameraId(const char* name) const {
  return sim::RequireId(model_, mjOBJ_CAMERA, name);
}

void CameraRenderer::SetFlags(bool colour) {
  for (int i = 0; i < mjNRNDFLAG; ++i) scene_.flags[i] = 0;
  scene_.flags[mjRND_CULL_FACE] = 1;
  if (colour) {
    scene_.flags[mjRND_SHADOW] = options_.shadows;
    scene_.flags[mjRND_REFLECTION] = options_.reflections;
    scene_.flags[mjRND_SKYBOX] = options_.skybox;
  }
}

RenderResult CameraRenderer::Render(mjData* data, int camera, cv::Mat* bgr, cv::Mat* depth) {
  if (camera < 0 || camera >= model_->ncam) {
    return {RenderStatus::kNoSuchCamera, "renderer: no camera with id " + std::to_string(camera)};
  }
  if (RenderResult r = gl_.MakeCurrent(); !r.ok()) return r;
  camera_.fixedcamid = camera;
  mjv_updateScene(model_, data, &option_, nullptr, &camera_, mjCAT_STATIC | mjCAT_DYNAMIC, &scene_);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  // geoms out of view still cast shadows and show in mirrors
  const bool out_of_view_shows = bgr != nullptr && (options_.shadows || options_.reflections);
  if (options_.frustum_culling && !out_of_view_shows) {
    CullOutsideView(model_, data, camera, static_cast<double>(width_) / height_, &scene_);
  }

  // one pass gives both images when the colour view draws nothing that depth must not see
  const bool colour_extras = options_.shadows || options_.reflections || options_.skybox;
  if (bgr != nullptr && depth != nullptr && colour_extras) {
    if (RenderResult r = Draw(nullptr, depth); !r.ok()) return r;
    return Draw(bgr, nullptr);
  }
  return Draw(bgr, depth);
}

RenderResult CameraRenderer::Draw(cv::Mat* bgr, cv::Mat* depth) {
  SetFlags(/*colour=*/bgr != nullptr);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(bgr != nullptr ? rgb_.data() : nullptr,
                 depth != nullptr ? zbuffer_.data() : nullptr, viewport, &context_);
  if (const int error = mjr_getError(); error != 0) {
    return {RenderStatus::kGlError, "renderer: opengl error " + std::to_string(error)};
  }
  if (bgr != nullptr) {
    // gl rows run bottom-up and its channels are rgb
    const cv::Mat rgb(height_, width_, CV_8UC3, rgb_.data());
    cv::Mat flipped;
    cv::flip(rgb, flipped, 0);
    bgr->release();
    cv::cvtColor(flipped, *bgr, cv::COLOR_RGB2BGR);
  }
  if (depth != nullptr) *depth = LinearizeDepth(zbuffer_.data(), width_, height_, planes_);
  return {};
}

}  // namespace lander::render
