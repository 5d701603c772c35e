#pragma once

#include <mujoco/mujoco.h>

namespace lander::render {

// drops from `scene` the model geoms whose bounding sphere (geom_rbound around geom_xpos, or a
// heightfield's box) lies wholly outside the view of camera `camera` with vertical field of view
// fovy and the image's aspect ratio (width / height). decorations and planes always stay. what is
// dropped could not have drawn a pixel of this view, but it could still cast a shadow into it or
// show in a reflection: cull only views drawn without those. returns the number dropped.
int CullOutsideView(const mjModel* model, const mjData* data, int camera, double aspect,
                    mjvScene* scene);

}  // namespace lander::render
