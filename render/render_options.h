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
  // leave out the geoms wholly outside the view (by their bounding spheres): the same pixels,
  // fewer draw calls. never for a colour view with shadows or reflections, where geoms out of
  // view can still show
  bool frustum_culling = true;
  // textures blend the two nearest mipmap levels (mujoco's GL_LINEAR_MIPMAP_LINEAR); off: the
  // nearest level, bilinear within it (GL_LINEAR_MIPMAP_NEAREST), about 2.5 ms less per
  // 640x480 view in software rendering and still free of aliasing
  bool trilinear_filtering = false;

  std::string Validate() const;
};

}  // namespace lander::render
