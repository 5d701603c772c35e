// mapping on a rendered known world: a lawn-mower survey 10 m over the collapsed_block preset,
// ground-truth depth from the stereo rig at the true camera poses, into the TSDF mesh and the
// OctoMap; both are checked against the world's ground-truth surface.
#include "tests/support/survey.h"

#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <vector>

#include "autonomy/mapping/mesh_writer.h"
#include "autonomy/mapping/occupancy_map.h"
#include "autonomy/mapping/tsdf_map.h"
#include "tests/render/test_scene.h"
#include "tests/support/lawn_mower.h"
#include "worlds/ground_truth.h"

namespace lander::mapping {
namespace {

constexpr double kAltitude = 10.0;  // m above the ground (the paper's survey)

struct Survey {
  msgs::CameraIntrinsics intrinsics;
  std::vector<test_support::PosedFrame> frames;
  worlds::GroundTruth truth;
  render::TestScene scene;  // the world's geoms, for what is inside a solid
};

// renders the survey once per test process
const Survey& TheSurvey() {
  static const Survey survey = [] {
    const worlds::World world = test_support::GenerateSurveyWorld({"collapsed_block", 5});
    render::TestScene scene = render::MakeScene(world.mjcf);
    // a 640x480, 60 deg camera 10 m up sees 11.5 m along x and 15.4 m along y (image rows run
    // along x at yaw 0): lanes 6 m apart in y, frames 5 m apart along x, every other lane flown
    // back (lawn-mower). the ground truth covers all of it: x within 13.3 m, y within 13.7 m
    const std::vector<Eigen::Vector3d> positions = test_support::LawnMowerFrames(
        Eigen::AlignedBox2d(Eigen::Vector2d(-7.5, -6.0), Eigen::Vector2d(7.5, 6.0)), 5.0, 6.0,
        kAltitude);
    msgs::CameraIntrinsics intrinsics;
    std::vector<test_support::PosedFrame> frames;
    test_support::RenderPosedSurvey(scene, positions, {}, [&](const test_support::SurveyFrame& f) {
      EXPECT_TRUE(f.rendered.status.ok()) << f.rendered.status.message;
      intrinsics = f.rendered.frame.intrinsics;
      frames.push_back({f.rendered.frame.depth, f.rendered.frame.left, f.T_W_C});
    });
    return Survey{intrinsics, std::move(frames),
                  worlds::GroundTruth::FromWorld(world.mjcf,
                                                 Eigen::AlignedBox2d(Eigen::Vector2d(-14.5, -14.5),
                                                                     Eigen::Vector2d(14.5, 14.5)),
                                                 worlds::GroundTruthOptions{}),
                  std::move(scene)};
  }();
  return survey;
}

// distance from p to the ground-truth surface seen as a 2.5d height field: each cell is a
// vertical segment from its height down to its lowest 4-neighbour (the walls between cells).
// searched within `reach` (m) of p in x, y; +inf when nothing is that near
double SurfaceDistance(const worlds::GroundTruth& truth, const Eigen::Vector3d& p, double reach) {
  const worlds::MapFrame& f = truth.frame();
  const cv::Mat& h = truth.height();
  int r0 = 0, c0 = 0;
  if (!f.CellOf(p.x(), p.y(), &r0, &c0)) return std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(std::ceil(reach / f.cell));
  double best = std::numeric_limits<double>::infinity();
  for (int r = std::max(0, r0 - n); r <= std::min(f.rows - 1, r0 + n); ++r) {
    for (int c = std::max(0, c0 - n); c <= std::min(f.cols - 1, c0 + n); ++c) {
      const float top = h.at<float>(r, c);
      if (std::isnan(top)) continue;
      float low = top;
      if (r > 0) low = std::min(low, h.at<float>(r - 1, c));
      if (r + 1 < f.rows) low = std::min(low, h.at<float>(r + 1, c));
      if (c > 0) low = std::min(low, h.at<float>(r, c - 1));
      if (c + 1 < f.cols) low = std::min(low, h.at<float>(r, c + 1));
      // the cell's square, not its centre: a point above a flat cell is at its height's distance
      const Eigen::Vector2d q = f.CellCentre(r, c);
      const Eigen::Vector2d outside =
          ((p.head<2>() - q).cwiseAbs().array() - 0.5 * f.cell).max(0.0).matrix();
      const double dz = p.z() > top ? p.z() - top : p.z() < low ? low - p.z() : 0.0;
      best = std::min(best, std::hypot(outside.norm(), dz));
    }
  }
  return best;
}

// the nearest surface, looking near first (most points are within a few cm)
double SurfaceDistance(const worlds::GroundTruth& truth, const Eigen::Vector3d& p) {
  const double near = SurfaceDistance(truth, p, 0.3);
  return near <= 0.3 ? near : SurfaceDistance(truth, p, 1.5);
}

// where the vertical line through (x, y) is inside static geom g: [bottom, top]; false if not.
// every geom but the ground is convex (DESIGN.md), so the line meets it in one span
bool VerticalSpan(const mjModel* m, const mjData* d, int g, double x, double y, double* bottom,
                  double* top) {
  const double reach = m->geom_rbound[g] + 1.0;
  const mjtNum* c = d->geom_xpos + 3 * g;
  const mjtNum above[3] = {x, y, c[2] + reach}, below[3] = {x, y, c[2] - reach};
  const mjtNum down[3] = {0, 0, -1}, up[3] = {0, 0, 1};
  auto cast = [&](const mjtNum* from, const mjtNum* dir) {
    if (m->geom_type[g] == mjGEOM_MESH) return mj_rayMesh(m, d, g, from, dir);
    if (m->geom_type[g] == mjGEOM_HFIELD) return mj_rayHfield(m, d, g, from, dir);
    return mju_rayGeom(c, d->geom_xmat + 9 * g, m->geom_size + 3 * g, from, dir, m->geom_type[g]);
  };
  const mjtNum d_down = cast(above, down);
  if (d_down < 0) return false;
  *top = above[2] - d_down;
  if (m->geom_type[g] == mjGEOM_HFIELD) {
    *bottom = -std::numeric_limits<double>::infinity();  // the ground is solid below
    return true;
  }
  const mjtNum d_up = cast(below, up);
  *bottom = d_up < 0 ? *top : below[2] + d_up;
  return true;
}

// true when the whole axis-aligned cube (centre c, edge size) lies inside one static geom:
// its corners (convex geoms) or its footprint sampled every 5 cm (the ground heightfield)
bool CubeInsideASolid(const render::TestScene& scene, const Eigen::Vector3d& c, double size) {
  const mjModel* m = scene.model.get();
  const mjData* d = scene.data.get();
  const double h = 0.5 * size;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0) continue;  // the vehicle
    const bool ground = m->geom_type[g] == mjGEOM_HFIELD;
    const Eigen::Vector2d centre(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]);
    if (!ground && (c.head<2>() - centre).norm() > m->geom_rbound[g] + size) continue;
    const double step = ground ? 0.05 : size;
    bool inside = true;
    for (double x = c.x() - h; inside && x <= c.x() + h + 1e-9; x += step) {
      for (double y = c.y() - h; inside && y <= c.y() + h + 1e-9; y += step) {
        double bottom, top;
        inside =
            VerticalSpan(m, d, g, x, y, &bottom, &top) && bottom <= c.z() - h && c.z() + h <= top;
      }
    }
    if (inside) return true;
  }
  return false;
}

double Quantile(std::vector<double> v, double q) {
  const std::size_t k = static_cast<std::size_t>(q * (v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

TEST(SurveyMapping, TsdfMeshLiesOnTheTrueSurfaceAndExports) {
  const Survey& s = TheSurvey();
  TsdfMap map{TsdfMapOptions{}};
  for (const test_support::PosedFrame& f : s.frames) {
    const TsdfIntegrateResult r = map.Integrate(f.depth, f.left, s.intrinsics, f.T_W_C);
    ASSERT_TRUE(r.ok()) << r.message;
  }
  const TriangleMesh mesh = map.ExtractMesh();
  ASSERT_GT(mesh.triangles.size(), 10000u);
  std::vector<double> d;
  d.reserve(mesh.vertices_W.size());
  for (const Eigen::Vector3d& p : mesh.vertices_W) d.push_back(SurfaceDistance(s.truth, p));
  const double median = Quantile(d, 0.5), p90 = Quantile(d, 0.9), p99 = Quantile(d, 0.99);
  std::printf(
      "  measured: %zu frames, %zu vertices, %zu triangles, %zu blocks (%.0f MB); vertex "
      "distance to the true surface: median %.4f m, 90%% %.4f m, 99%% %.3f m\n",
      s.frames.size(), mesh.vertices_W.size(), mesh.triangles.size(), map.blocks(),
      map.memory_bytes() / 1e6, median, p90, p99);
  EXPECT_LE(median, 0.1);  // the bound: one voxel
  // the yardstick itself: 30 cm over the flat launch pad is 30 cm from the surface
  const double pad = s.truth.HeightAt(0.0, 0.0);
  EXPECT_NEAR(SurfaceDistance(s.truth, Eigen::Vector3d(0.05, 0.05, pad + 0.3)), 0.3, 0.02);

  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "survey_mesh";
  std::filesystem::create_directories(dir);
  for (const char* name : {"survey.ply", "survey.glb"}) {
    const std::filesystem::path path = dir / name;
    const MeshWriteResult w = WriteMesh(mesh, path.string());
    ASSERT_TRUE(w.ok()) << w.message;
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    EXPECT_EQ(scene->mMeshes[0]->mNumVertices, mesh.vertices_W.size());
    EXPECT_EQ(scene->mMeshes[0]->mNumFaces, mesh.triangles.size());
  }
  std::filesystem::remove_all(dir);
}

TEST(SurveyMapping, OctomapOccupiesTheSurfaceFreesNothingInsideAndReReads) {
  const Survey& s = TheSurvey();
  OccupancyMap map{OccupancyMapOptions{}};
  for (const test_support::PosedFrame& f : s.frames) map.Insert(f.depth, s.intrinsics, f.T_W_C);
  const double r = map.options().resolution;
  int occupied = 0, near_surface = 0, free_cells = 0, free_inside = 0;
  for (auto it = map.tree().begin_leafs(); it != map.tree().end_leafs(); ++it) {
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    const double size = it.getSize();
    if (map.tree().isNodeOccupied(*it)) {
      ++occupied;
      // within one cell: the leaf centre's distance less half its diagonal
      near_surface += SurfaceDistance(s.truth, c) - 0.5 * std::sqrt(3.0) * size <= r;
      continue;
    }
    ++free_cells;
    // inside a solid: the whole leaf within one geom (a void under a slab or a canopy is air,
    // though the height map covers it)
    free_inside += CubeInsideASolid(s.scene, c, size);
  }
  std::printf(
      "  measured: %d occupied leaves, %.1f%% within one cell of the true surface; %d "
      "free leaves, %d inside a solid\n",
      occupied, 100.0 * near_surface / std::max(occupied, 1), free_cells, free_inside);
  ASSERT_GT(occupied, 1000);
  EXPECT_GE(near_surface, 0.95 * occupied);
  EXPECT_EQ(free_inside, 0);

  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "survey.bt";
  map.Save(path.string());
  octomap::OcTree read(0.1);
  ASSERT_TRUE(read.readBinary(path.string()));
  EXPECT_DOUBLE_EQ(read.getResolution(), r);
  EXPECT_EQ(read.getNumLeafNodes(), map.tree().getNumLeafNodes());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lander::mapping
