#include "tests/render/test_scene.h"

#include "sim/vehicle_mjcf.h"
#include "sim/vehicle_options.h"

namespace lander::render {

void TestScene::PlaceBody(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_W_B) {
  const int body = sim::RequireId(model.get(), mjOBJ_BODY, sim::mjcf_names::kVehicleBody);
  mjtNum* qpos = data->qpos + model->jnt_qposadr[model->body_jntadr[body]];
  for (int i = 0; i < 3; ++i) qpos[i] = p_W[i];
  qpos[3] = q_W_B.w();
  qpos[4] = q_W_B.x();
  qpos[5] = q_W_B.y();
  qpos[6] = q_W_B.z();
  mj_forward(model.get(), data.get());
}

void TestScene::PlaceLeftCamera(const Eigen::Vector3d& p_W, double yaw) {
  const Eigen::Quaterniond q_W_B(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  // the left optical centre sits at (0, baseline / 2, -drop) in B
  const Eigen::Vector3d p_B_left(0.0, 0.5 * camera.baseline, -camera.drop);
  PlaceBody(p_W - q_W_B * p_B_left, q_W_B);
}

Eigen::Isometry3d TestScene::SiteInWorld(const char* name) const {
  const int site = sim::RequireId(model.get(), mjOBJ_SITE, name);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // site_xmat is row-major
  T.linear() =
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data->site_xmat + 9 * site);
  T.translation() = Eigen::Map<const Eigen::Vector3d>(data->site_xpos + 3 * site);
  return T;
}

TestScene MakeScene(const sim::WorldMjcf& world, const sim::StereoCameraOptions& camera) {
  TestScene scene;
  scene.camera = camera;
  sim::StartPose start;
  scene.model = sim::LoadMjcf(sim::BuildMjcf(world, sim::VehicleOptions{}, camera, start, 0.002),
                              world.files, "render test model");
  scene.data.reset(mj_makeData(scene.model.get()));
  mj_forward(scene.model.get(), scene.data.get());
  return scene;
}

sim::WorldMjcf Geoms(const std::string& worldbody, const std::string& assets) {
  sim::WorldMjcf world;
  world.assets = assets;
  world.worldbody =
      "\n    <light name=\"sun\" directional=\"true\" pos=\"0 0 50\" dir=\"0.3 0.2 -1\" "
      "castshadow=\"false\"/>\n" +
      worldbody;
  return world;
}

}  // namespace lander::render
