// generated worlds: determinism, loadability in mujoco's own loader, convex collision geoms,
// textured surfaces, and pieces that rest on what is below them.
#include "worlds/generator.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/mujoco_model.h"
#include "worlds/ground.h"
#include "worlds/layout.h"
#include "worlds/world_document.h"

namespace lander::worlds {
namespace {

int warnings = 0;
void CountWarning(const char* message) {
  ++warnings;
  ADD_FAILURE() << "mujoco warning: " << message;
}

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("lander_worlds_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

TEST(Generate, SameSeedGivesByteIdenticalFilesAndAnotherSeedDiffers) {
  WorldSpec spec = Preset("collapsed_block");
  spec.seed = 7;
  const auto a = TempDir("seed_a"), b = TempDir("seed_b"), c = TempDir("seed_c");
  WriteWorldDocument(Generate(spec).mjcf, a);
  WriteWorldDocument(Generate(spec).mjcf, b);
  spec.seed = 8;
  WriteWorldDocument(Generate(spec).mjcf, c);
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(a)) {
    const auto name = entry.path().filename();
    EXPECT_EQ(ReadAll(a / name), ReadAll(b / name)) << name;
    ++files;
  }
  EXPECT_GE(files, 5u);  // world.xml, three textures, the ground heightfield's tiles
  EXPECT_NE(ReadAll(a / "world.xml"), ReadAll(c / "world.xml"));
  // the middle tile (a 60 m world is nine tiles a side)
  EXPECT_NE(ReadAll(a / "ground_4_4.bin"), ReadAll(c / "ground_4_4.bin"));
  EXPECT_FALSE(ReadAll(a / "ground_4_4.bin").empty());
  EXPECT_NE(ReadAll(a / "tex_grain.png"), ReadAll(c / "tex_grain.png"));
}

TEST(Generate, InvalidSpecNamesTheField) {
  WorldSpec spec;
  spec.debris_size_max = 0.01;
  try {
    Generate(spec);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("debris_size"), std::string::npos) << e.what();
  }
}

class EveryPreset : public ::testing::TestWithParam<std::string> {};

// written to disk, the document loads in mujoco's own loader with its assets beside it, without
// warnings, and steps without warnings
TEST_P(EveryPreset, LoadsInMujocosOwnLoaderWithoutWarnings) {
  sim::InstallMujocoHandlers();
  warnings = 0;
  auto* const previous = mju_user_warning;
  mju_user_warning = CountWarning;
  const auto dir = TempDir("load_" + GetParam());
  const World world = Generate(Preset(GetParam()));
  WriteWorldDocument(world.mjcf, dir);
  char error[1024] = "";
  std::unique_ptr<mjModel, ModelDeleter> m(
      mj_loadXML((dir / "world.xml").c_str(), nullptr, error, sizeof(error)));
  ASSERT_TRUE(m) << error;
  mjData* d = mj_makeData(m.get());
  for (int i = 0; i < 10; ++i) mj_step(m.get(), d);
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << "warning " << w;
  mj_deleteData(d);
  mju_user_warning = previous;
  EXPECT_EQ(warnings, 0);
  EXPECT_GT(m->ngeom, GetParam() == "flat_control" ? 10 : 200);
}

// every collision geom is convex: primitives, heightfields, or meshes whose every vertex lies
// behind every face plane; every visible geom carries a textured material
TEST_P(EveryPreset, CollisionGeomsAreConvexAndSurfacesTextured) {
  const World world = Generate(Preset(GetParam()));
  const sim::ModelPtr m = sim::LoadMjcf(WorldDocument(world.mjcf), world.mjcf.files, GetParam());
  int meshes = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const int type = m->geom_type[g];
    EXPECT_NE(type, mjGEOM_PLANE);
    if (m->geom_group[g] < 3) {
      ASSERT_GE(m->geom_matid[g], 0) << mj_id2name(m.get(), mjOBJ_GEOM, g);
      EXPECT_GE(m->mat_texid[m->geom_matid[g]], 0) << mj_id2name(m.get(), mjOBJ_GEOM, g);
    }
    if (type != mjGEOM_MESH || (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0)) continue;
    ++meshes;
    const int id = m->geom_dataid[g];
    const float* v = m->mesh_vert + 3 * m->mesh_vertadr[id];
    const int* f = m->mesh_face + 3 * m->mesh_faceadr[id];
    const int nv = m->mesh_vertnum[id];
    for (int k = 0; k < m->mesh_facenum[id]; ++k) {
      const Eigen::Vector3d a(v[3 * f[3 * k]], v[3 * f[3 * k] + 1], v[3 * f[3 * k] + 2]);
      const Eigen::Vector3d b(v[3 * f[3 * k + 1]], v[3 * f[3 * k + 1] + 1],
                              v[3 * f[3 * k + 1] + 2]);
      const Eigen::Vector3d c(v[3 * f[3 * k + 2]], v[3 * f[3 * k + 2] + 1],
                              v[3 * f[3 * k + 2] + 2]);
      const Eigen::Vector3d n = (b - a).cross(c - a);
      // slivers' normals are as uncertain as single-precision vertices over their short sides
      if (n.norm() < 1e-6) continue;
      for (int i = 0; i < nv; ++i) {
        const Eigen::Vector3d p(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
        ASSERT_LE(n.normalized().dot(p - a), 1e-4) << mj_id2name(m.get(), mjOBJ_GEOM, g);
      }
    }
  }
  if (GetParam() != "flat_control") {
    EXPECT_GT(meshes, 20);
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, EveryPreset,
                         ::testing::Values("collapsed_block", "rubble_field", "flat_control"));

// the placement of stacked pieces against analytic rest heights
TEST(Layout, DroppedPiecesRestOnWhatIsBelow) {
  const Ground ground(std::vector<float>(11 * 11, 0.25f), 11, 11, -5, -5, 1.0);
  Scene scene;
  Layout layout(scene, ground, -5, 5, -5, 5);
  const Eigen::Quaterniond I = Eigen::Quaterniond::Identity();
  // a 1 m cube rests on the flat ground
  std::vector<Solid> cube{
      BoxSolid("cube", Eigen::Vector3d(0, 0, 9), I, Eigen::Vector3d(0.5, 0.5, 0.5), "")};
  layout.Drop(cube);
  EXPECT_NEAR(cube[0].geom.pos.z(), 0.75, 1e-9);
  // a plate half over the cube rests on the cube's top, not on the ground
  std::vector<Solid> plate{
      BoxSolid("plate", Eigen::Vector3d(0.6, 0, 9), I, Eigen::Vector3d(0.5, 0.5, 0.05), "")};
  layout.Drop(plate);
  EXPECT_NEAR(plate[0].geom.pos.z(), 1.25 + 0.05, 1e-9);
  // a box tilted 30 deg about x rests on its lowest edge: centre at h/2 cos + w/2 sin above
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitX()));
  std::vector<Solid> tilted{
      BoxSolid("tilted", Eigen::Vector3d(-3, -3, 9), tilt, Eigen::Vector3d(0.3, 0.4, 0.1), "")};
  layout.Drop(tilted);
  EXPECT_NEAR(tilted[0].geom.pos.z(), 0.25 + 0.1 * std::cos(M_PI / 6) + 0.4 * std::sin(M_PI / 6),
              1e-9);
  // a sphere dropped onto the cube's edge touches it at the edge: centre at distance r
  std::vector<Solid> ball{RoundSolid(GeomType::kSphere, "ball", Eigen::Vector3d(-0.5 - 0.1, 0, 9),
                                     I, Eigen::Vector3d(0.2, 0, 0), "")};
  layout.Drop(ball);
  const Eigen::Vector3d edge(-0.5, 0, 1.25);
  EXPECT_NEAR((ball[0].geom.pos - edge).norm(), 0.2, 0.01);
}

// the operator launches from a clear pad: no pole leans over it. many poles round the pad, half
// of them leaning up to 35 deg, on twenty worlds: without the rule some lean within the pad
TEST(Generate, NoPoleLeansOverTheLaunchPad) {
  WorldSpec spec = Preset("collapsed_block");
  spec.size_x = spec.size_y = 16;  // poles crowd round the pad
  spec.building_count = spec.car_count = spec.tree_count = spec.broken_wall_count = 0;
  spec.debris_density = spec.debris_pile_density = 0;
  spec.pole_count = 30;
  int leaning = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    spec.seed = seed;
    for (const Geom& g : BuildScene(spec).geoms) {
      if (g.name.rfind("pole", 0) != 0) continue;
      const Eigen::Vector3d half_axis = g.quat * Eigen::Vector3d(0, 0, g.size.y());
      const Eigen::Vector2d a = (g.pos - half_axis).head<2>(), b = (g.pos + half_axis).head<2>();
      const double t = (b - a).squaredNorm() > 0
                           ? std::clamp(-a.dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0)
                           : 0.0;
      EXPECT_GE((a + t * (b - a)).norm() - g.size.x(), spec.launch_pad_radius)
          << "seed " << seed << " " << g.name;
      leaning += (b - a).norm() > 1.0;
    }
  }
  EXPECT_GT(leaning, 100);  // the poles do lean
}

}  // namespace
}  // namespace lander::worlds
