#pragma once

#include <string>

namespace lander::render {

// how colour views are drawn. depth is always drawn without shadows, reflections, skybox, fog
// or haze, and without multisampling (the model sets offsamples = 0), so every depth pixel is
// one surface's depth.
struct RenderOptions {
  bool shadows = true;      // colour: shadows from lights that cast them
  bool reflections = true;  // colour: mirror images on reflective materials
  bool skybox = true;       // colour: the model's skybox texture behind everything
  int max_geoms = 10000;    // capacity of the visual scene (geoms drawn per view)

  std::string Validate() const;
};

}  // namespace lander::render
