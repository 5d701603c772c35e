#include "render/frustum_cull.h"

#include <Eigen/Core>
#include <cmath>

namespace lander::render {
namespace {

using Vector5d = Eigen::Matrix<double, 5, 1>;

// how far the geom reaches beyond its centre along each of the view's outward plane normals
// (rows of `normals`, camera frame); false when it is unbounded (planes). geoms by their
// bounding sphere (geom_rbound), heightfields by their box: a flat tile's is far tighter
bool Reach(const mjModel* model, const mjData* data, int geom, const Eigen::Matrix3d& R_cam_W,
           const Eigen::Matrix<double, 5, 3>& normals, Eigen::Vector3d* centre_W, Vector5d* reach) {
  const Eigen::Map<const Eigen::Vector3d> p_W(data->geom_xpos + 3 * geom);
  if (model->geom_type[geom] != mjGEOM_HFIELD) {
    const double radius = model->geom_rbound[geom];
    *centre_W = p_W;
    reach->setConstant(radius);
    return radius > 0.0;
  }
  // the field spans its half sizes in x and y, and z from -base to +elevation
  const mjtNum* size = model->hfield_size + 4 * model->geom_dataid[geom];
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_W_geom(data->geom_xmat +
                                                                                9 * geom);
  *centre_W = p_W + R_W_geom.col(2) * 0.5 * (size[2] - size[3]);
  const Eigen::Vector3d half(size[0], size[1], 0.5 * (size[2] + size[3]));
  *reach = (normals * R_cam_W * R_W_geom).cwiseAbs() * half;
  return true;
}

}  // namespace

int CullOutsideView(const mjModel* model, const mjData* data, int camera, double aspect,
                    mjvScene* scene) {
  // the camera frame: mujoco cameras look along their -z with +y up
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_W_cam(data->cam_xmat +
                                                                               9 * camera);
  const Eigen::Matrix3d R_cam_W = R_W_cam.transpose();
  const Eigen::Map<const Eigen::Vector3d> p_W_cam(data->cam_xpos + 3 * camera);
  const double half_v = 0.5 * model->cam_fovy[camera] * M_PI / 180.0;
  const double half_h = std::atan(aspect * std::tan(half_v));
  const double cos_v = std::cos(half_v), sin_v = std::sin(half_v);
  const double cos_h = std::cos(half_h), sin_h = std::sin(half_h);
  // outward normals of the image plane and the four side planes, all through the camera
  Eigen::Matrix<double, 5, 3> normals;
  normals << 0, 0, 1,  //
      0, cos_v, sin_v, 0, -cos_v, sin_v, cos_h, 0, sin_h, -cos_h, 0, sin_h;

  int kept = 0;
  for (int i = 0; i < scene->ngeom; ++i) {
    const mjvGeom& g = scene->geoms[i];
    Eigen::Vector3d centre_W;
    Vector5d reach;
    bool outside = false;
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < model->ngeom &&
        Reach(model, data, g.objid, R_cam_W, normals, &centre_W, &reach)) {
      // outside when the whole geom lies beyond one of the planes
      const Vector5d beyond = normals * (R_cam_W * (centre_W - p_W_cam));
      outside = ((beyond - reach).array() > 0.0).any();
    }
    if (!outside) scene->geoms[kept++] = g;
  }
  const int dropped = scene->ngeom - kept;
  scene->ngeom = kept;
  return dropped;
}

}  // namespace lander::render
