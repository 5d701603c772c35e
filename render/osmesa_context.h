#pragma once

#include <GL/osmesa.h>

#include <vector>

#include "render/render_status.h"

namespace lander::render {

// one off-screen OpenGL context of mesa's software renderer. mujoco draws into its own
// framebuffer object, so the context's default buffer is only what OSMesaMakeCurrent needs.
// several contexts may live in one process; whoever renders makes its own context current.
class OsMesaContext {
 public:
  // throws std::runtime_error when mesa cannot create the context
  OsMesaContext(int width, int height);
  ~OsMesaContext();

  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // binds this context to the calling thread
  RenderResult MakeCurrent();

 private:
  OSMesaContext context_ = nullptr;
  int width_;
  int height_;
  std::vector<unsigned char> buffer_;  // rgba, width * height
};

}  // namespace lander::render
