#include "render/render_options.h"

#include "core/validation.h"

namespace lander::render {

std::string RenderOptions::Validate() const {
  if (max_geoms < 1 || max_geoms > 1000000) {
    return FieldError("max_geoms", max_geoms, "must be in [1, 1000000]");
  }
  return "";
}

}  // namespace lander::render
