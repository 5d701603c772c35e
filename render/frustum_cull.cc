#include "render/frustum_cull.h"

#include <Eigen/Core>
#include <cmath>

namespace lander::render {

int CullOutsideView(const mjModel* model, const mjData* data, int camera, double aspect,
                    mjvScene* scene) {
  // the camera frame: mujoco cameras look along their -z with +y up
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_W_cam(data->cam_xmat +
                                                                               9 * camera);
  const Eigen::Map<const Eigen::Vector3d> p_W_cam(data->cam_xpos + 3 * camera);
  const double half_v = 0.5 * model->cam_fovy[camera] * M_PI / 180.0;
  const double half_h = std::atan(aspect * std::tan(half_v));
  const double cos_v = std::cos(half_v), sin_v = std::sin(half_v);
  const double cos_h = std::cos(half_h), sin_h = std::sin(half_h);

  int kept = 0;
  for (int i = 0; i < scene->ngeom; ++i) {
    const mjvGeom& g = scene->geoms[i];
    const double radius = g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < model->ngeom
                              ? model->geom_rbound[g.objid]
                              : 0.0;
    bool outside = false;
    if (radius > 0.0) {
      const Eigen::Vector3d p_W(g.pos[0], g.pos[1], g.pos[2]);
      const Eigen::Vector3d c = R_W_cam.transpose() * (p_W - p_W_cam);
      const double depth = -c.z();
      // signed distance of the centre beyond each side plane of the view (and the image plane),
      // outward positive: outside when the whole sphere is beyond one of them
      outside = depth < -radius || c.y() * cos_v - depth * sin_v > radius ||
                -c.y() * cos_v - depth * sin_v > radius || c.x() * cos_h - depth * sin_h > radius ||
                -c.x() * cos_h - depth * sin_h > radius;
    }
    if (!outside) scene->geoms[kept++] = g;
  }
  const int dropped = scene->ngeom - kept;
  scene->ngeom = kept;
  return dropped;
}

}  // namespace lander::render
