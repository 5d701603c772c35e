// the operator's mesh on analytic scenes: exact depth of a plane, a box and a sphere from known
// poses must give a mesh on the true surface, coloured from the image, that survives export; and
// a map that spills far blocks to a file must give the mesh of one that keeps them all.
#include "autonomy/mapping/tsdf_map.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <tuple>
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
  for (double radius : {0.0, -1.0, double(NAN)}) {
    o = TsdfMapOptions{};
    o.resident_radius = radius;
    EXPECT_NE(o.Validate().find("resident_radius"), std::string::npos) << radius;
    EXPECT_THROW(TsdfMap{o}, std::invalid_argument);
  }
  o.resident_radius = INFINITY;  // never spill
  EXPECT_EQ(o.Validate(), "");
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

// ---- bounded memory: blocks past resident_radius spilled to a file ----

// the surface two meshes of one field share whatever order their blocks were met in: vertices
// (position, colour) and triangles (their vertices' positions from the least one on, winding
// kept) sorted, compared exactly; normals, sums over the triangles in mesh order, to rounding
void ExpectSameSurface(const TriangleMesh& a, const TriangleMesh& b) {
  using Point = std::array<double, 3>;
  const auto point = [](const Eigen::Vector3d& p) { return Point{p.x(), p.y(), p.z()}; };
  struct Sorted {
    std::vector<std::tuple<Point, Point, Point>> vertices;  // position, colour, normal
    std::vector<std::array<Point, 3>> triangles;
  };
  const auto sorted = [&](const TriangleMesh& m) {
    Sorted s;
    for (std::size_t i = 0; i < m.vertices_W.size(); ++i) {
      s.vertices.emplace_back(point(m.vertices_W[i]), point(m.colours[i].cast<double>()),
                              point(m.normals_W[i]));
    }
    for (const Eigen::Vector3i& t : m.triangles) {
      std::array<Point, 3> p = {point(m.vertices_W[t(0)]), point(m.vertices_W[t(1)]),
                                point(m.vertices_W[t(2)])};
      std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());
      s.triangles.push_back(p);
    }
    std::sort(s.vertices.begin(), s.vertices.end());
    std::sort(s.triangles.begin(), s.triangles.end());
    return s;
  };
  const Sorted sa = sorted(a), sb = sorted(b);
  ASSERT_EQ(sa.vertices.size(), sb.vertices.size());
  ASSERT_EQ(sa.triangles.size(), sb.triangles.size());
  EXPECT_TRUE(sa.triangles == sb.triangles);
  std::size_t moved = 0, recoloured = 0;
  double normal = 0.0;
  for (std::size_t i = 0; i < sa.vertices.size(); ++i) {
    const auto& [pa, ca, na] = sa.vertices[i];
    const auto& [pb, cb, nb] = sb.vertices[i];
    moved += pa != pb;
    recoloured += ca != cb;
    for (int k = 0; k < 3; ++k) normal = std::max(normal, std::abs(na[k] - nb[k]));
  }
  EXPECT_EQ(moved, 0u);
  EXPECT_EQ(recoloured, 0u);
  EXPECT_LT(normal, 1e-9);
}

bool SameBytes(const TriangleMesh& a, const TriangleMesh& b) {
  return a.vertices_W == b.vertices_W && a.normals_W == b.normals_W && a.colours == b.colours &&
         a.triangles == b.triangles;
}

TsdfMapOptions Radius(double resident_radius) {
  TsdfMapOptions o;
  o.resident_radius = resident_radius;
  return o;
}

// ground and a box, tile borders (x = 0, y = 0) through the box
Scene GroundAndBox() {
  Scene scene = Ground();
  scene.boxes.push_back({{-1.05, -0.85, 0.0}, {0.95, 1.15, 1.5}});
  return scene;
}

// lanes along x at 6 m over a 24 m x 8 m strip, 4 m apart, so that each lane sees the last one's
// ground again after flying away from it, and a frame every metre
std::vector<Eigen::Isometry3d> Strip() {
  std::vector<Eigen::Isometry3d> poses;
  for (int lane = 0; lane < 3; ++lane) {
    for (int i = 0; i <= 24; ++i) {
      const double x = lane % 2 == 0 ? -12.0 + i : 12.0 - i, y = -4.0 + 4.0 * lane;
      poses.push_back(LookAt({x, y, 6.0}, {x, y, 0.0}));
    }
  }
  return poses;
}

TEST(TsdfMap, NothingSpilledIsOpenThreeDsOwnMesh) {
  const TsdfMap near = Fuse(GroundAndBox(), Survey(false));  // the default radius: 30 m
  const TsdfMap all = Fuse(GroundAndBox(), Survey(false), Radius(INFINITY));
  EXPECT_EQ(near.spilled_blocks(), 0u);
  TsdfMeshStats stats;
  const TriangleMesh mesh = near.ExtractMesh(&stats);
  EXPECT_EQ(stats.tiles, 0);
  EXPECT_EQ(stats.peak_bytes, near.memory_bytes());
  EXPECT_TRUE(SameBytes(mesh, all.ExtractMesh()));
}

TEST(TsdfMap, SpillingGivesTheMeshOfAMapThatKeepsEverything) {
  // 6 m: under the reach of a frame (5.8 m to its footprint's corner), so that blocks are also
  // spilled and read back from one frame to the next, besides on the lanes' revisits
  const TsdfMap spilling = Fuse(GroundAndBox(), Strip(), Radius(6.0));
  const TsdfMap keeping = Fuse(GroundAndBox(), Strip(), Radius(INFINITY));
  std::printf("  measured: %zu blocks resident, %zu spilled; %zu kept\n", spilling.blocks(),
              spilling.spilled_blocks(), keeping.blocks());
  EXPECT_EQ(keeping.spilled_blocks(), 0u);
  EXPECT_GT(spilling.spilled_blocks(), spilling.blocks());
  EXPECT_EQ(spilling.blocks() + spilling.spilled_blocks(), keeping.blocks());
  TsdfMeshStats stats;
  const TriangleMesh mesh = spilling.ExtractMesh(&stats);
  EXPECT_GE(stats.tiles, 4);  // 24 m x 12 m seen, in 12.8 m tiles
  ASSERT_GT(mesh.triangles.size(), 10000u);
  ExpectSameSurface(mesh, keeping.ExtractMesh());
  // and the same frames give the same bytes
  EXPECT_TRUE(SameBytes(mesh, Fuse(GroundAndBox(), Strip(), Radius(6.0)).ExtractMesh()));
}

TEST(TsdfMap, ARevisitAfterSpillingFusesIntoTheSameVoxels) {
  // over the box, 30 m east (the box's blocks spilled), and back over it from other poses
  std::vector<Eigen::Isometry3d> poses;
  for (double x = -2.0; x <= 2.0; x += 1.0) poses.push_back(LookAt({x, 0, 6}, {x, 0, 0}));
  for (double x = 4.0; x <= 30.0; x += 2.0) poses.push_back(LookAt({x, 0, 6}, {x, 0, 0}));
  const std::size_t away = poses.size();
  for (double x = 2.5; x >= -2.5; x -= 1.0) poses.push_back(LookAt({x, 1, 6}, {x, 0, 0}));
  TsdfMap spilling{Radius(8.0)};
  TsdfMap keeping{Radius(INFINITY)};
  const msgs::CameraIntrinsics K = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  const Scene scene = GroundAndBox();
  std::size_t resident_away = 0, spilled_away = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Image f = Render(scene, K, poses[i]);
    ASSERT_TRUE(spilling.Integrate(f.depth, f.left, K, poses[i]).ok());
    ASSERT_TRUE(keeping.Integrate(f.depth, f.left, K, poses[i]).ok());
    if (i + 1 == away) {
      resident_away = spilling.blocks();
      spilled_away = spilling.spilled_blocks();
    }
  }
  std::printf("  measured: away %zu resident, %zu spilled; back %zu resident, %zu spilled\n",
              resident_away, spilled_away, spilling.blocks(), spilling.spilled_blocks());
  // at x = 30 only blocks within 8 m of it are in memory: the box's are in the file
  EXPECT_GT(spilled_away, resident_away);
  // a block read back and fused again: no second box top over the first, the mesh of a map that
  // never let go of it
  const TriangleMesh mesh = spilling.ExtractMesh();
  ExpectSameSurface(mesh, keeping.ExtractMesh());
  int top = 0;
  double highest = -1.0;
  for (const Eigen::Vector3d& p : mesh.vertices_W) {
    top += std::abs(p.x()) < 0.8 && std::abs(p.y()) < 0.8 && p.z() > 1.4;
    highest = std::max(highest, p.z());
  }
  EXPECT_NEAR(highest, 1.5, 0.01);
  EXPECT_GT(top, 100);
}

TEST(TsdfMap, ResidentMemoryStaysBoundedOverALongSurveyAndTheMeshCoversIt) {
  // 40 m x 40 m in lanes 8 m apart at 10 m, a frame every 2 m
  const double radius = 12.0;
  const Scene scene = GroundAndBox();
  const msgs::CameraIntrinsics K = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  TsdfMap map{Radius(radius)};
  std::size_t most = 0;
  for (double y = -20.0, lane = 0; y <= 20.0; y += 8.0, ++lane) {
    for (double i = 0; i <= 40.0; i += 2.0) {
      const double x = static_cast<int>(lane) % 2 == 0 ? -20.0 + i : 20.0 - i;
      const Eigen::Isometry3d T = LookAt({x, y, 10}, {x, y, 0});
      const Image f = Render(scene, K, T);
      ASSERT_TRUE(map.Integrate(f.depth, f.left, K, T).ok());
      EXPECT_EQ(map.memory_bytes(), map.blocks() * 16 * 16 * 16 * 48);  // 48 bytes a voxel
      most = std::max(most, map.blocks());
    }
  }
  // resident: the block columns whose centre is within the radius, two layers of them around
  // z = 0 (the truncation reaches under the ground's block layer), and the box's
  const double columns = M_PI * std::pow(radius / 1.6 + 0.71, 2);
  const std::size_t bound = static_cast<std::size_t>(2 * columns) + 8;
  const std::size_t all = map.blocks() + map.spilled_blocks();
  std::printf("  measured: at most %zu blocks resident (bound %zu) of %zu\n", most, bound, all);
  EXPECT_LE(most, bound);
  EXPECT_GT(all, 2 * bound);  // the survey held in memory would break it
  TsdfMeshStats stats;
  const TriangleMesh mesh = map.ExtractMesh(&stats);
  // meshing holds the resident blocks and a tile at a time, not the survey
  EXPECT_LT(stats.peak_bytes, map.memory_bytes() + 300 * map.memory_bytes() / map.blocks());
  Eigen::AlignedBox3d seen;
  for (const Eigen::Vector3d& p : mesh.vertices_W) seen.extend(p);
  EXPECT_LT(seen.min().x(), -25.0);
  EXPECT_GT(seen.max().x(), 25.0);
  EXPECT_LT(seen.min().y(), -23.0);
  EXPECT_GT(seen.max().y(), 23.0);
  EXPECT_LE(MedianDistance(mesh, scene), 0.02);
}

TEST(TsdfMap, ASpillFileThatCannotBeWrittenIsReportedAndTheBlocksKept) {
  // a file size limit of 0: the spill file can be created but not written (EFBIG, its signal
  // ignored), as on a full disk
  rlimit previous{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &previous), 0);
  const auto signal_before = std::signal(SIGXFSZ, SIG_IGN);
  rlimit none = previous;
  none.rlim_cur = 0;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &none), 0);
  TsdfMap map{Radius(6.0)};
  const msgs::CameraIntrinsics K = msgs::CameraIntrinsics::FromFovy(320, 240, 60.0);
  std::vector<TsdfIntegrateResult> results;
  for (const Eigen::Isometry3d& T : Strip()) {
    const Image f = Render(GroundAndBox(), K, T);
    results.push_back(map.Integrate(f.depth, f.left, K, T));
  }
  setrlimit(RLIMIT_FSIZE, &previous);
  std::signal(SIGXFSZ, signal_before);
  const auto failed = std::find_if(results.begin(), results.end(),
                                   [](const TsdfIntegrateResult& r) { return !r.ok(); });
  ASSERT_NE(failed, results.end());
  EXPECT_EQ(failed->status, TsdfStatus::kSpillFailed);
  EXPECT_NE(failed->message.find("tsdf spill file: cannot write block"), std::string::npos)
      << failed->message;
  EXPECT_NE(failed->message.find("File too large"), std::string::npos) << failed->message;
  std::printf("  message: %s\n", failed->message.c_str());
  // every frame fused, nothing lost: the blocks stayed
  EXPECT_EQ(map.frames(), static_cast<int>(results.size()));
  EXPECT_EQ(map.spilled_blocks(), 0u);
  ExpectSameSurface(map.ExtractMesh(),
                    Fuse(GroundAndBox(), Strip(), Radius(INFINITY)).ExtractMesh());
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
