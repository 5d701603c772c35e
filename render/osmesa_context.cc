#include "render/osmesa_context.h"

#include <stdexcept>

namespace lander::render {

OsMesaContext::OsMesaContext(int width, int height)
    : width_(width), height_(height), buffer_(static_cast<size_t>(width) * height * 4) {
  // rgba with 24-bit depth and 8-bit stencil: what mujoco's own osmesa sample asks for
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context_ == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
}

OsMesaContext::~OsMesaContext() {
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context_);
}

RenderResult OsMesaContext::MakeCurrent() {
  if (OSMesaGetCurrentContext() == context_) return {};
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    return {RenderStatus::kContextFailed, "OSMesaMakeCurrent failed"};
  }
  return {};
}

}  // namespace lander::render
