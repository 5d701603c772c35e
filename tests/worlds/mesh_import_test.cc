// mesh import: round trips through assimp's formats, concave collision, hostile files.
#include "worlds/mesh_import.h"

#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "sim/mujoco_model.h"
#include "worlds/convex_pieces.h"
#include "worlds/ground_truth.h"
#include "worlds/imported_mesh.h"
#include "worlds/world_document.h"

namespace lander::worlds {
namespace {

// one directory per test: ctest runs the tests of this file in parallel processes
std::filesystem::path Dir() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("lander_worlds_mesh_" + std::string(test->test_suite_name()) + "_" + test->name());
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Write(const std::string& name, const std::string& bytes) {
  const auto path = Dir() / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

std::string Obj(const TriangleMesh& mesh) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& f : mesh.faces)
    out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
  return out.str();
}

// a closed, lopsided box (12 triangles, outward faces): asymmetric so axis mix-ups show
TriangleMesh Block() {
  TriangleMesh m;
  const Eigen::Vector3d lo(-0.5, -0.25, 0.0), hi(1.5, 0.75, 0.4);
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                            i & 4 ? hi.z() : lo.z());
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.faces.emplace_back(t[0], t[1], t[2]);
  return m;
}

double SignedVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& f : m.faces)
    v += m.vertices[f[0]].dot(m.vertices[f[1]].cross(m.vertices[f[2]])) / 6.0;
  return v;
}

Eigen::AlignedBox3d Bounds(const TriangleMesh& m) {
  Eigen::AlignedBox3d b;
  for (const auto& v : m.vertices) b.extend(v);
  return b;
}

TEST(MeshImport, ObjReadsBackTheMesh) {
  const TriangleMesh block = Block();
  const TriangleMesh read = LoadMesh(Write("block.obj", Obj(block)));
  EXPECT_EQ(read.faces.size(), 12u);
  // assimp holds single-precision vertices
  EXPECT_NEAR(SignedVolume(read), SignedVolume(block), 1e-6);
  EXPECT_TRUE(Bounds(read).isApprox(Bounds(block), 1e-6));
  EXPECT_TRUE(IsClosed(read));
}

struct Format {
  std::string id, extension;
  bool y_up;  // assimp hands some formats (3ds) over with +y up
};
void PrintTo(const Format& f, std::ostream* out) { *out << f.id; }
class RoundTrip : public ::testing::TestWithParam<Format> {};

// exported by assimp's own writer, each format reads back as the same solid: same triangles,
// same bounds, same volume and orientation
TEST_P(RoundTrip, FormatKeepsTheSolid) {
  const auto [format, extension, y_up] = GetParam();
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(Write("source.obj", Obj(Block())), 0);
  ASSERT_TRUE(scene) << importer.GetErrorString();
  const std::string path = (Dir() / ("block_" + format + "." + extension)).string();
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(scene, format, path), aiReturn_SUCCESS) << exporter.GetErrorString();
  MeshLoadOptions options;
  options.y_up = y_up;
  const TriangleMesh read = LoadMesh(path, options);
  EXPECT_EQ(read.faces.size(), 12u) << format;
  EXPECT_NEAR(SignedVolume(read), SignedVolume(Block()), 1e-5) << format;
  EXPECT_TRUE(Bounds(read).isApprox(Bounds(Block()), 1e-5))
      << format << ": " << Bounds(read).min().transpose() << " / "
      << Bounds(read).max().transpose();
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip,
                         ::testing::Values(Format{"obj", "obj", false}, Format{"ply", "ply", false},
                                           Format{"plyb", "ply", false},
                                           Format{"stl", "stl", false},
                                           Format{"stlb", "stl", false},
                                           Format{"gltf2", "gltf", false},
                                           Format{"glb2", "glb", false}, Format{"3ds", "3ds", true},
                                           Format{"collada", "dae", false}),
                         [](const auto& info) { return info.param.id; });

TEST(MeshImport, YUpAndScaleOptions) {
  MeshLoadOptions options;
  options.y_up = true;
  options.scale = 2.0;
  const TriangleMesh read = LoadMesh(Write("yup.obj", Obj(Block())), options);
  const Eigen::AlignedBox3d b = Bounds(read);
  // file y (up) is W z; file z becomes W -y
  EXPECT_NEAR(b.min().z(), 2 * -0.25, 1e-6);
  EXPECT_NEAR(b.max().z(), 2 * 0.75, 1e-6);
  EXPECT_NEAR(b.min().y(), 2 * -0.4, 1e-6);
  EXPECT_NEAR(SignedVolume(read), 8 * SignedVolume(Block()), 1e-5);
}

// a closed bowl: outer wall up to a rim, an ellipsoidal hollow down to 8 cm above the base
TriangleMesh Bowl() {
  std::vector<Eigen::Vector2d> profile{{0.0, 0.0}, {0.5, 0.0}, {0.6, 0.4}};  // (radius, z), outside
  for (int i = 0; i <= 12; ++i) {  // the hollow, from the rim inwards
    const double r = 0.5 * std::cos(0.5 * M_PI * i / 12.0);
    profile.emplace_back(r, 0.4 - 0.32 * std::sqrt(std::max(0.0, 1.0 - (r / 0.5) * (r / 0.5))));
  }
  profile.back().x() = 0.0;
  TriangleMesh m;
  const int segments = 32, n = static_cast<int>(profile.size());
  auto index = [&](int p, int s) { return p * segments + (s % segments); };
  for (const Eigen::Vector2d& rz : profile) {
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      m.vertices.emplace_back(rz.x() * std::cos(a), rz.x() * std::sin(a), rz.y());
    }
  }
  for (int p = 0; p + 1 < n; ++p) {
    for (int s = 0; s < segments; ++s) {
      // the profile runs outwards-up-inwards-down: this winding faces outwards
      m.faces.emplace_back(index(p, s), index(p + 1, s + 1), index(p + 1, s));
      m.faces.emplace_back(index(p, s), index(p, s + 1), index(p + 1, s + 1));
    }
  }
  return m;
}

TEST(MeshImport, BallDroppedIntoAConcaveBowlReachesItsBottom) {
  const TriangleMesh bowl = LoadMesh(Write("bowl.obj", Obj(Bowl())));
  EXPECT_GT(SignedVolume(bowl), 0.0);
  WorldSpec spec = Preset("flat_control");
  spec.size_x = spec.size_y = 8;
  spec.launch_pad_radius = 3.5;
  MeshPlacement placement;
  placement.piece_size = 0.1;
  World world = WorldAroundMesh(bowl, false, placement, spec);
  const double radius = 0.08, bottom = 0.08;
  world.mjcf.worldbody +=
      "\n    <body name=\"ball\" pos=\"0.03 -0.02 1.0\"><freejoint/>"
      "<geom type=\"sphere\" size=\"0.08\" density=\"2000\"/></body>";
  const sim::ModelPtr m = sim::LoadMjcf(WorldDocument(world.mjcf), world.mjcf.files, "bowl");
  mjData* d = mj_makeData(m.get());
  for (int k = 0; k < 2000; ++k) mj_step(m.get(), d);
  const int body = mj_name2id(m.get(), mjOBJ_BODY, "ball");
  const Eigen::Vector3d p(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  mj_deleteData(d);
  // at the bottom of the hollow, not on a hull spanning the rim (0.4 + r)
  EXPECT_NEAR(p.z(), bottom + radius, 0.02) << p.transpose();
  // within the hollow's flat bottom: where its ideal surface is less than 1 cm above the lowest
  // point (r < 0.124 m)
  EXPECT_LT(p.head<2>().norm(), 0.12) << p.transpose();
}

TEST(MeshImport, TerrainMeshCollidesAsItsRasterisedTop) {
  // a v-shaped valley, open surface: z = 0.5 |x| + 0.1 y over 6 x 6 m
  TriangleMesh valley;
  const int n = 13;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = -3 + 0.5 * i, y = -3 + 0.5 * j;
      valley.vertices.emplace_back(x, y, 0.5 * std::abs(x) + 0.1 * y + 1.0);
    }
  }
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      valley.faces.emplace_back(a, a + 1, a + n + 1);
      valley.faces.emplace_back(a, a + n + 1, a + n);
    }
  }
  const TriangleMesh read = LoadMesh(Write("valley.stl", [&] {
    // binary stl by hand: 80-byte header, count, then normal + 3 vertices + attribute per facet
    std::string s(80, '\0');
    const uint32_t count = static_cast<uint32_t>(valley.faces.size());
    s.append(reinterpret_cast<const char*>(&count), 4);
    for (const auto& f : valley.faces) {
      float data[12] = {0, 0, 1};
      for (int k = 0; k < 3; ++k) {
        for (int c = 0; c < 3; ++c)
          data[3 + 3 * k + c] = static_cast<float>(valley.vertices[f[k]][c]);
      }
      s.append(reinterpret_cast<const char*>(data), sizeof(data));
      s.append(2, '\0');
    }
    return s;
  }()));
  const World world = WorldAroundMesh(read, true, MeshPlacement{}, Preset("flat_control"));
  const GroundTruth gt = GroundTruth::FromWorld(world.mjcf, world.area, GroundTruthOptions{});
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(0.02, 0.3), Eigen::Vector2d(1.23, -2.1), Eigen::Vector2d(-2.2, 1.7)}) {
    const double truth = 0.5 * std::abs(p.x()) + 0.1 * p.y() + 1.0;
    // within the heightfield's 0.1 m sampling of the crease and the cell's own offset
    EXPECT_NEAR(gt.HeightAt(p.x(), p.y()), truth, 0.05) << p.transpose();
  }
  EXPECT_NEAR(gt.SlopeAt(1.5, 0.0), std::atan(std::hypot(0.5, 0.1)) * 180 / M_PI, 0.2);
}

// the message of the runtime_error LoadMesh throws ("" if it does not throw)
std::string LoadError(const std::string& path) {
  try {
    LoadMesh(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

void ExpectError(const std::string& path, const std::string& problem) {
  const std::string error = LoadError(path);
  ASSERT_FALSE(error.empty()) << path << " loaded";
  EXPECT_EQ(error.rfind(path, 0), 0u) << error;  // names the file first
  EXPECT_NE(error.find(problem), std::string::npos) << error;
}

std::string BinaryStl(const std::vector<float>& facet_values, uint32_t claimed_facets) {
  std::string s(80, '\0');
  s.append(reinterpret_cast<const char*>(&claimed_facets), 4);
  s.append(reinterpret_cast<const char*>(facet_values.data()), facet_values.size() * sizeof(float));
  s.append(2, '\0');
  return s;
}

TEST(MeshImport, BrokenFilesGiveOneClearError) {
  ExpectError((Dir() / "no_such_file.obj").string(), "does not exist");
  ExpectError(Dir().string(), "not a regular file");
  ExpectError(Write("empty.obj", ""), "empty");
  ExpectError(Write("garbage.glb", "glTF\x02\x00\x00\x00 this is not a binary gltf at all"),
              "assimp");
  ExpectError(Write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no ");
  ExpectError(Write("nan.stl", BinaryStl({0, 0, 1, NAN, 0, 0, 1, 0, 0, 0, 1, 0}, 1)), "not finite");
  ExpectError(Write("inf.stl", BinaryStl({0, 0, 1, 0, 0, 0, INFINITY, 0, 0, 0, 1, 0}, 1)),
              "not finite");
  ExpectError(Write("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "");
  ExpectError(
      Write("index.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
      "");
  ExpectError(Write("missing_buffer.gltf",
                    R"({"asset":{"version":"2.0"},"buffers":[{"uri":"missing.bin","byteLength":36}],
                        "bufferViews":[{"buffer":0,"byteLength":36}],
                        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",
                                      "min":[0,0,0],"max":[1,1,0]}],
                        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
                        "nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})"),
              "");
  ExpectError(Write("huge.obj", "v 0 0 0\nv 1e9 0 0\nv 0 1 0\nf 1 2 3\n"), "max_extent");
  // a header that claims a billion facets over a file of one
  ExpectError(Write("claims.stl", BinaryStl({0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}, 1000000000u)),
              "");
  ExpectError(
      Write("claims.ply",
            "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n\x01\x02"),
      "");
}

}  // namespace
}  // namespace lander::worlds
