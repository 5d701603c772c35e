// culling geoms outside the camera's view: it drops exactly those that cannot draw a pixel, and
// the rendered images stay byte for byte what they were without it.
#include "render/frustum_cull.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <string>

#include "render/camera_renderer.h"
#include "sim/vehicle_mjcf.h"
#include "tests/render/test_scene.h"
#include "worlds/generator.h"
#include "worlds/ground.h"
#include "worlds/materials.h"
#include "worlds/scene_mjcf.h"
#include "worlds/textures.h"
#include "worlds/world_spec.h"

namespace lander::render {
namespace {

int LeftCamera(const TestScene& scene) {
  return mj_name2id(scene.model.get(), mjOBJ_CAMERA, sim::mjcf_names::kStereoLeft);
}

// the scene the renderer would draw for the left camera, before any culling
struct LeftView {
  explicit LeftView(const TestScene& test) : camera(LeftCamera(test)) {
    mjv_defaultScene(&scene);
    mjv_makeScene(test.model.get(), &scene, 1000);
    mjvOption option;
    mjv_defaultOption(&option);
    mjvCamera view;
    mjv_defaultCamera(&view);
    view.type = mjCAMERA_FIXED;
    view.fixedcamid = camera;
    mjv_updateScene(test.model.get(), test.data.get(), &option, nullptr, &view, mjCAT_ALL, &scene);
  }
  ~LeftView() { mjv_freeScene(&scene); }
  LeftView(const LeftView&) = delete;
  LeftView& operator=(const LeftView&) = delete;

  int camera;
  mjvScene scene;
};

// the model geoms of the scene, by name
std::vector<std::string> GeomNames(const mjModel* m, const mjvScene& scene) {
  std::vector<std::string> names;
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& g = scene.geoms[i];
    if (g.objtype != mjOBJ_GEOM) continue;
    const char* name = mj_id2name(m, mjOBJ_GEOM, g.objid);
    names.emplace_back(name != nullptr ? name : "");
  }
  return names;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// spheres of radius 0.5 m around a camera 5 m above the origin (60 degree vertical, 4:3 view, the
// image's x along -y_W): at a sphere centre's depth of 4.5 m the view's half-width along y_W is
// 4.5 tan(30) 4/3 = 3.46 m, and its side plane leans out by atan(0.77) = 37.6 degrees
TEST(FrustumCull, DropsExactlyTheSpheresWhollyOutsideTheView) {
  TestScene scene = MakeScene(
      Geoms("<geom type=\"plane\" size=\"0 0 1\"/>\n"
            "<geom name=\"below\" type=\"sphere\" size=\"0.5\" pos=\"0 0 0.5\"/>\n"
            "<geom name=\"above\" type=\"sphere\" size=\"0.5\" pos=\"0 0 8\"/>\n"
            "<geom name=\"far_side\" type=\"sphere\" size=\"0.5\" pos=\"0 30 0.5\"/>\n"
            // centre 0.44 m beyond the edge, 0.44 cos(37.6) = 0.35 m from the side plane: part
            // of it shows
            "<geom name=\"straddling\" type=\"sphere\" size=\"0.5\" pos=\"0 3.9 0.5\"/>\n"
            // 0.74 m beyond, 0.59 m from the plane: wholly outside, though close
            "<geom name=\"just_outside\" type=\"sphere\" size=\"0.5\" pos=\"0 -4.2 0.5\"/>\n"));
  scene.PlaceLeftCamera(Eigen::Vector3d(0.0, 0.0, 5.0));
  LeftView view(scene);
  mjvScene& v = view.scene;
  const std::vector<std::string> before = GeomNames(scene.model.get(), v);
  ASSERT_TRUE(Contains(before, "above") && Contains(before, "far_side"))
      << ::testing::PrintToString(before);

  const int dropped =
      CullOutsideView(scene.model.get(), scene.data.get(), view.camera, 640.0 / 480.0, &v);
  const std::vector<std::string> after = GeomNames(scene.model.get(), v);
  EXPECT_TRUE(Contains(after, "below"));
  EXPECT_TRUE(Contains(after, "straddling"));
  EXPECT_FALSE(Contains(after, "above"));     // behind the camera
  EXPECT_FALSE(Contains(after, "far_side"));  // beyond the view's edge
  EXPECT_FALSE(Contains(after, "just_outside"));
  EXPECT_EQ(dropped, static_cast<int>(before.size() - after.size()));
}

// a 40 m ground in 8 m tiles (seams at +-4 m and +-12 m) seen from 10 m over the origin: the view
// reaches 7.7 m along y_W and 5.8 m along x_W at the ground (8.1 m and 6.1 m at the tiles'
// bases, 0.5 m lower), so exactly the 3 x 3 tiles round the origin can draw a pixel. mujoco
// gives heightfields no bounding radius: without their box none would be dropped
TEST(FrustumCull, DropsTheGroundTilesWhollyOutsideTheView) {
  worlds::Scene world;
  worlds::AddStandardMaterials(world, 0, 64, 4.0);
  const worlds::Ground ground(std::vector<float>(81 * 81, 0.0f), 81, 81, -20, -20, 0.5);
  ground.AddTo(world, "ground", worlds::materials::kGround, true);
  ASSERT_EQ(world.geoms.size(), 26u);  // the collision field, never drawn, and 5 x 5 tiles
  TestScene scene = MakeScene(worlds::ToWorldMjcf(world));
  scene.PlaceLeftCamera(Eigen::Vector3d(0.0, 0.0, 10.0));
  LeftView view(scene);
  mjvScene& v = view.scene;
  CullOutsideView(scene.model.get(), scene.data.get(), view.camera, 640.0 / 480.0, &v);
  std::vector<std::string> tiles;
  for (const std::string& name : GeomNames(scene.model.get(), v)) {
    if (name.rfind("ground_", 0) == 0) tiles.push_back(name);
  }
  std::sort(tiles.begin(), tiles.end());
  const std::vector<std::string> central = {"ground_1_1", "ground_1_2", "ground_1_3",
                                            "ground_2_1", "ground_2_2", "ground_2_3",
                                            "ground_3_1", "ground_3_2", "ground_3_3"};
  EXPECT_EQ(tiles, central);
}

// a rubble world seen from poses that leave most of it out of view, level and banked: colour and
// depth with culling are the same bytes as without
TEST(FrustumCull, RubbleViewsAreTheSameBytesWithAndWithoutCulling) {
  worlds::WorldSpec spec = worlds::Preset("collapsed_block");
  spec.size_x = spec.size_y = 30.0;
  spec.ground_cell = 0.2;
  TestScene scene = MakeScene(worlds::Generate(spec).mjcf);
  RenderOptions culled, full;
  culled.shadows = culled.reflections = culled.skybox = false;
  full = culled;
  full.frustum_culling = false;
  CameraRenderer with(scene.model.get(), 640, 480, culled);
  CameraRenderer without(scene.model.get(), 640, 480, full);
  const int left = LeftCamera(scene);
  const struct {
    Eigen::Vector3d p_W;
    double roll;
  } poses[] = {{{0, 0, 10}, 0.0}, {{-9, 6, 4}, 0.0}, {{5, -8, 10}, 0.35}, {{11, 11, 2.5}, -0.5}};
  for (const auto& pose : poses) {
    scene.PlaceBody(pose.p_W,
                    Eigen::Quaterniond(Eigen::AngleAxisd(pose.roll, Eigen::Vector3d::UnitX())));
    cv::Mat bgr_a, depth_a, bgr_b, depth_b;
    ASSERT_TRUE(with.Render(scene.data.get(), left, &bgr_a, &depth_a).ok());
    ASSERT_TRUE(without.Render(scene.data.get(), left, &bgr_b, &depth_b).ok());
    EXPECT_EQ(cv::norm(bgr_a, bgr_b, cv::NORM_INF), 0.0) << pose.p_W.transpose();
    // NaN (nothing drawn) compares unequal to itself: compare the raw bits
    const cv::Mat bits_a(depth_a.size(), CV_32S, depth_a.data);
    const cv::Mat bits_b(depth_b.size(), CV_32S, depth_b.data);
    EXPECT_EQ(cv::countNonZero(bits_a != bits_b), 0) << pose.p_W.transpose();
  }
}

}  // namespace
}  // namespace lander::render
