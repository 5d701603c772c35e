// the operator's mesh on analytic scenes: exact depth of a plane, a box and a sphere from known
// poses must give a mesh on the true surface, coloured from the image, that survives export.
#include "autonomy/mapping/tsdf_map.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "autonomy/mapping/mesh_writer.h"
#include "tests/support/camera_poses.h"
#include "tests/support/ray_caster.h"

namespace lander::mapping {
namespace {

using test_support::Box;
using test_support::Ground;
using test_support::Image;
using test_support::LookAt;
using test_support::Render;
using test_support::Scene;

double Median(std::vector<double> v) {
  if (v.empty()) return 1e300;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double MedianDistance(const TriangleMesh& mesh, const Scene& scene) {
  std::vector<double> d;
  for (const Eigen::Vector3d& p : mesh.vertices_W) d.push_back(scene.Distance(p));
  return Median(d);
}

TsdfMap Fuse(const Scene& scene, const std::vector<Eigen::Isometry3d>& poses,
             const TsdfMapOptions& options = {}) {
  const msgs::CameraIntrinsics K = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  TsdfMap map(options);
  for (const Eigen::Isometry3d& T_W_C : poses) {
    const Image f = Render(scene, K, T_W_C);
    const TsdfIntegrateResult r = map.Integrate(f.depth, f.left, K, T_W_C);
    EXPECT_TRUE(r.ok()) << r.message;
    EXPECT_GT(r.valid_pixels, 0);
  }
  return map;
}

// a 4 x 3 grid of downward views 6 m over the scene, and two oblique views
std::vector<Eigen::Isometry3d> Survey(bool oblique = true) {
  std::vector<Eigen::Isometry3d> poses;
  for (double x = -3.0; x <= 3.0; x += 2.0) {
    for (double y = -2.0; y <= 2.0; y += 2.0) {
      poses.push_back(LookAt({x, y, 6.0}, {x, y, 0.0}));
    }
  }
  if (oblique) {
    poses.push_back(LookAt({-6.0, -4.0, 5.0}, {0.0, 0.0, 0.5}));
    poses.push_back(LookAt({6.0, 4.0, 5.0}, {0.0, 0.0, 0.5}));
  }
  return poses;
}

TEST(TsdfMap, DefaultOptionsAreValidAndBadOnesNamed) {
  EXPECT_EQ(TsdfMapOptions{}.Validate(), "");
  TsdfMapOptions o;
  o.voxel_size = 0.0;
  EXPECT_NE(o.Validate().find("voxel_size"), std::string::npos);
  o = TsdfMapOptions{};
  o.truncation = 0.05;  // under one voxel
  EXPECT_NE(o.Validate().find("truncation"), std::string::npos);
  o = TsdfMapOptions{};
  o.max_range = 0.01;
  EXPECT_NE(o.Validate().find("max_range"), std::string::npos);
  o = TsdfMapOptions{};
  o.block_voxels = 1;
  EXPECT_NE(o.Validate().find("block_voxels"), std::string::npos);
  o = TsdfMapOptions{};
  o.allocation_stride = 0;
  EXPECT_NE(o.Validate().find("allocation_stride"), std::string::npos);
  EXPECT_THROW(TsdfMap{o}, std::invalid_argument);
  o = TsdfMapOptions{};
  o.threads = -1;
  EXPECT_NE(o.Validate().find("threads"), std::string::npos);
  EXPECT_THROW(TsdfMap{o}, std::invalid_argument);
}

TEST(TsdfMap, PlaneMeshLiesOnThePlaneFacesUpAndTakesItsColours) {
  Scene scene = Ground();
  const TsdfMap map = Fuse(scene, Survey());
  const TriangleMesh mesh = map.ExtractMesh();
  ASSERT_GT(mesh.triangles.size(), 1000u);
  ASSERT_EQ(mesh.colours.size(), mesh.vertices_W.size());
  ASSERT_EQ(mesh.normals_W.size(), mesh.vertices_W.size());
  const double median = MedianDistance(mesh, scene);
  int up = 0, west = 0, west_red = 0, east = 0, east_green = 0;
  int inner = 0;
  for (std::size_t i = 0; i < mesh.vertices_W.size(); ++i) {
    // inside the downward views' footprint (the oblique views add ragged far ground)
    const Eigen::Vector3d& p = mesh.vertices_W[i];
    if (std::abs(p.x()) < 6.0 && std::abs(p.y()) < 4.0) {
      ++inner;
      up += mesh.normals_W[i].z() > 0.99;
    }
    const Eigen::Vector3f& c = mesh.colours[i];
    // away from the colour edge at x = 0 the colour is the image's, bgr turned to rgb
    if (mesh.vertices_W[i].x() < -0.3) {
      ++west;
      west_red += (c - Eigen::Vector3f(1, 0, 0)).norm() < 0.02;
    } else if (mesh.vertices_W[i].x() > 0.3) {
      ++east;
      east_green += (c - Eigen::Vector3f(0, 1, 0)).norm() < 0.02;
    }
  }
  std::printf("  measured: %zu vertices, median distance %.4f m, %d/%d inner normals up\n",
              mesh.vertices_W.size(), median, up, inner);
  // exact depth of a plane: the field is linear across it, so what is left is open3d's
  // nearest-pixel depth lookup in the oblique views, far under a voxel
  EXPECT_LE(median, 0.01);
  ASSERT_GT(inner, 1000);
  EXPECT_EQ(up, inner);
  ASSERT_GT(west, 100);
  ASSERT_GT(east, 100);
  EXPECT_EQ(west_red, west);
  EXPECT_EQ(east_green, east);
}

TEST(TsdfMap, BoxOnTheGroundIsMeshedOnItsFaces) {
  Scene scene = Ground();
  scene.boxes.push_back({{-1.05, -0.85, 0.0}, {0.95, 1.15, 1.5}});
  const TsdfMap map = Fuse(scene, Survey());
  const TriangleMesh mesh = map.ExtractMesh();
  std::vector<double> on_box;
  int top = 0, top_blue = 0;
  for (std::size_t i = 0; i < mesh.vertices_W.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices_W[i];
    if (p.z() < 0.3) continue;  // the ground and the seam where it meets the box
    on_box.push_back(scene.Distance(p));
    // the colour of the top face, seen face-on. (the sides, seen at grazing angles from above,
    // take some ground colour: a projective tsdf colours the free voxels in front of a surface
    // with what the ray behind them hit)
    const Box& b = scene.boxes[0];
    if (p.z() > 1.4 && p.x() > b.min.x() + 0.15 && p.x() < b.max.x() - 0.15 &&
        p.y() > b.min.y() + 0.15 && p.y() < b.max.y() - 0.15) {
      ++top;
      top_blue += (mesh.colours[i] - Eigen::Vector3f(0, 0, 1)).norm() < 0.02;
    }
  }
  const double median = MedianDistance(mesh, scene), median_box = Median(on_box);
  std::printf("  measured: median distance %.4f m overall, %.4f m on the box (%zu vertices)\n",
              median, median_box, on_box.size());
  ASSERT_GT(on_box.size(), 300u);
  EXPECT_LE(median, 0.02);
  EXPECT_LE(median_box, 0.02);
  ASSERT_GT(top, 100);
  EXPECT_EQ(top_blue, top);
  // the box top is at 1.5 m: a vertex there, none above
  double highest = -1.0;
  for (const Eigen::Vector3d& p : mesh.vertices_W) highest = std::max(highest, p.z());
  EXPECT_NEAR(highest, 1.5, 0.01);
}

TEST(TsdfMap, SphereSeenFromAllSidesIsMeshedOnItsSurfaceWithNormalsOutward) {
  Scene scene;  // no ground
  const Eigen::Vector3d c(0.3, -0.2, 2.0);
  scene.spheres.push_back({c, 1.2});
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 8; ++i) {
    const double a = i * M_PI / 4.0;
    poses.push_back(LookAt(c + 4.0 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.5), c));
    poses.push_back(LookAt(c + 4.0 * Eigen::Vector3d(std::cos(a), std::sin(a), -0.5), c));
  }
  poses.push_back(LookAt(c + Eigen::Vector3d(0, 0, 4.5), c));
  poses.push_back(LookAt(c - Eigen::Vector3d(0, 0, 4.5), c));
  const TsdfMap map = Fuse(scene, poses);
  const TriangleMesh mesh = map.ExtractMesh();
  int outward = 0;
  for (std::size_t i = 0; i < mesh.vertices_W.size(); ++i) {
    outward += mesh.normals_W[i].dot((mesh.vertices_W[i] - c).normalized()) > 0.9;
  }
  const double median = MedianDistance(mesh, scene);
  std::printf("  measured: %zu vertices, median distance %.4f m, %d outward normals\n",
              mesh.vertices_W.size(), median, outward);
  // ~4 pi r^2 / voxel^2 crossings: a closed surface
  EXPECT_GT(mesh.vertices_W.size(), 1000u);
  EXPECT_LE(median, 0.02);
  EXPECT_GE(outward, 0.95 * mesh.vertices_W.size());
}

TEST(TsdfMap, SameFramesGiveTheSameMeshWithAnyThreadCount) {
  Scene scene = Ground();
  scene.boxes.push_back({{-1, -1, 0}, {1, 1, 1}});
  const TriangleMesh a = Fuse(scene, Survey(false)).ExtractMesh();
  const TriangleMesh b = Fuse(scene, Survey(false)).ExtractMesh();
  ASSERT_EQ(a.vertices_W.size(), b.vertices_W.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_TRUE(a.vertices_W == b.vertices_W);
  EXPECT_TRUE(a.colours == b.colours);
  EXPECT_TRUE(a.triangles == b.triangles);
  // each voxel is fused on its own, so open3d's threads change nothing
  TsdfMapOptions all_cores;
  all_cores.threads = 0;
  const TriangleMesh c = Fuse(scene, Survey(false), all_cores).ExtractMesh();
  EXPECT_TRUE(a.vertices_W == c.vertices_W);
  EXPECT_TRUE(a.colours == c.colours);
  EXPECT_TRUE(a.triangles == c.triangles);
}

TEST(TsdfMap, DepthOutsideTheRangeAndInvalidInputAreNotFused) {
  Scene scene = Ground();
  const msgs::CameraIntrinsics K = msgs::CameraIntrinsics::FromFovy(160, 120, 60.0);
  const Eigen::Isometry3d T = LookAt({0, 0, 6}, {0, 0, 0});
  const Image f = Render(scene, K, T);
  TsdfMapOptions near;
  near.max_range = 5.0;  // the ground is 6 m away
  TsdfMap map(near);
  TsdfIntegrateResult r = map.Integrate(f.depth, f.left, K, T);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.valid_pixels, 0);
  EXPECT_TRUE(map.ExtractMesh().triangles.empty());

  r = map.Integrate(cv::Mat(K.height, K.width, CV_64F, 6.0), f.left, K, T);
  EXPECT_EQ(r.status, TsdfStatus::kInvalidInput);
  EXPECT_NE(r.message.find("depth"), std::string::npos);
  r = map.Integrate(f.depth, cv::Mat(), K, T);
  EXPECT_EQ(r.status, TsdfStatus::kInvalidInput);
  EXPECT_NE(r.message.find("left"), std::string::npos);
  msgs::CameraIntrinsics bad = K;
  bad.fx = 0.0;
  EXPECT_EQ(map.Integrate(f.depth, f.left, bad, T).status, TsdfStatus::kInvalidInput);
  Eigen::Isometry3d nan_pose = T;
  nan_pose.translation().x() = NAN;
  EXPECT_EQ(map.Integrate(f.depth, f.left, K, nan_pose).status, TsdfStatus::kInvalidInput);
  EXPECT_EQ(map.frames(), 1);
}

TEST(TsdfMap, GreyImagesColourTheMeshGrey) {
  Scene scene = Ground();
  const msgs::CameraIntrinsics K = msgs::CameraIntrinsics::FromFovy(160, 120, 60.0);
  const Eigen::Isometry3d T = LookAt({0, 0, 6}, {0, 0, 0});
  const Image f = Render(scene, K, T);
  TsdfMap map{TsdfMapOptions{}};
  ASSERT_TRUE(
      map.Integrate(f.depth, cv::Mat(K.height, K.width, CV_8UC1, cv::Scalar(51)), K, T).ok());
  const TriangleMesh mesh = map.ExtractMesh();
  ASSERT_FALSE(mesh.colours.empty());
  for (const Eigen::Vector3f& c : mesh.colours) {
    ASSERT_LT((c - Eigen::Vector3f::Constant(0.2f)).norm(), 1e-3);
  }
}

// ---- export ----

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    Scene scene = Ground();
    scene.boxes.push_back({{-1, -1, 0}, {1, 1, 1}});
    mesh_ = Fuse(scene, Survey()).ExtractMesh();
    dir_ = std::filesystem::path(::testing::TempDir()) / "lander_mesh_files";
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // re-imports without post-processing (no vertex joining) and checks the counts
  void ExpectReimports(const std::filesystem::path& path) {
    Assimp::Importer importer;
    const aiScene* s = importer.ReadFile(path.string(), 0);
    ASSERT_NE(s, nullptr) << importer.GetErrorString();
    ASSERT_EQ(s->mNumMeshes, 1u);
    const aiMesh* m = s->mMeshes[0];
    EXPECT_EQ(m->mNumVertices, mesh_.vertices_W.size());
    EXPECT_EQ(m->mNumFaces, mesh_.triangles.size());
    EXPECT_TRUE(m->HasVertexColors(0));
    EXPECT_TRUE(m->HasNormals());
    // the first triangle's indices and a vertex survive (ascii ply: 6 significant digits)
    ASSERT_GT(m->mNumFaces, 0u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(static_cast<int>(m->mFaces[0].mIndices[k]), mesh_.triangles[0][k]);
    }
    const std::size_t i = mesh_.vertices_W.size() / 2;
    const aiVector3D& v = m->mVertices[i];
    EXPECT_NEAR(v.x, mesh_.vertices_W[i].x(), 1e-4);
    EXPECT_NEAR(v.y, mesh_.vertices_W[i].y(), 1e-4);
    EXPECT_NEAR(v.z, mesh_.vertices_W[i].z(), 1e-4);
    EXPECT_NEAR(m->mColors[0][i].r, mesh_.colours[i].x(), 1e-2);
    EXPECT_NEAR(m->mColors[0][i].g, mesh_.colours[i].y(), 1e-2);
    EXPECT_NEAR(m->mColors[0][i].b, mesh_.colours[i].z(), 1e-2);
  }

  TriangleMesh mesh_;
  std::filesystem::path dir_;
};

TEST_F(MeshFiles, PlyReimportsWithAssimp) {
  const std::filesystem::path path = dir_ / "mesh.ply";
  const MeshWriteResult r = WriteMesh(mesh_, path.string());
  ASSERT_TRUE(r.ok()) << r.message;
  ExpectReimports(path);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".partial"));
}

TEST_F(MeshFiles, GlbReimportsWithAssimpAndIsYUp) {
  const std::filesystem::path path = dir_ / "mesh.GLB";
  const MeshWriteResult r = WriteMesh(mesh_, path.string());
  ASSERT_TRUE(r.ok()) << r.message;
  ExpectReimports(path);
  // the root node turns W's up (z) into gltf's up (y)
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(path.string(), 0);
  ASSERT_NE(s, nullptr);
  aiVector3D up(0, 0, 1);
  up *= s->mRootNode->mTransformation;
  EXPECT_NEAR(up.y, 1.0, 1e-6);
}

TEST_F(MeshFiles, WriteErrorsAreReportedNotThrown) {
  // the parent is a regular file: no user (root neither) can create a file under it
  const std::filesystem::path blocker = dir_ / "not_a_directory";
  std::ofstream(blocker) << "x";
  const std::filesystem::path path = blocker / "mesh.ply";
  MeshWriteResult r = WriteMesh(mesh_, path.string());
  EXPECT_EQ(r.status, MeshWriteStatus::kWriteFailed);
  EXPECT_NE(r.message.find(path.string()), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path));

  r = WriteMesh(mesh_, (dir_ / "mesh.obj").string());
  EXPECT_EQ(r.status, MeshWriteStatus::kUnknownFormat);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "mesh.obj"));
  r = WriteMesh(TriangleMesh{}, (dir_ / "empty.glb").string());
  EXPECT_EQ(r.status, MeshWriteStatus::kInvalidMesh);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "empty.glb"));
  TriangleMesh broken = mesh_;
  broken.triangles.push_back(Eigen::Vector3i(0, 1, static_cast<int>(mesh_.vertices_W.size())));
  EXPECT_EQ(WriteMesh(broken, (dir_ / "broken.ply").string()).status,
            MeshWriteStatus::kInvalidMesh);
}

TEST_F(MeshFiles, AFailedWriteLeavesAnExistingFileUntouched) {
  const std::filesystem::path path = dir_ / "kept.ply";
  std::ofstream(path) << "previous";
  EXPECT_EQ(WriteMesh(TriangleMesh{}, path.string()).status, MeshWriteStatus::kInvalidMesh);
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "previous");
}

}  // namespace
}  // namespace lander::mapping
