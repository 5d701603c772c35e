#include "worlds/scene_mjcf.h"

#include <cstring>

#include "core/number_text.h"
#include "worlds/static_bodies.h"

namespace lander::worlds {
namespace {

template <typename Vector>
void AppendVector(std::string& out, const Vector& v) {
  for (int i = 0; i < v.size(); ++i) {
    if (i) out += ' ';
    AppendNumber(out, v[i]);
  }
}

template <typename T>
void AppendBytes(std::string& out, const T* data, size_t count) {
  out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

// mujoco's binary mesh: int nvertex, nnormal, ntexcoord, nface; float vertex[3 nv],
// texcoord[2 nt]; int face[3 nf]
std::string MshBytes(const MeshAsset& m) {
  std::string out;
  const int header[4] = {static_cast<int>(m.vertices.size()), 0,
                         static_cast<int>(m.texcoords.size()), static_cast<int>(m.faces.size())};
  AppendBytes(out, header, 4);
  for (const Eigen::Vector3f& v : m.vertices) AppendBytes(out, v.data(), 3);
  for (const Eigen::Vector2f& t : m.texcoords) AppendBytes(out, t.data(), 2);
  for (const Eigen::Vector3i& f : m.faces) AppendBytes(out, f.data(), 3);
  return out;
}

// mujoco's binary heightfield: int nrow, ncol; float data[nrow ncol], row 0 at -y
std::string HfieldBytes(const HfieldAsset& h) {
  std::string out;
  const int header[2] = {h.nrow, h.ncol};
  AppendBytes(out, header, 2);
  AppendBytes(out, h.data.data(), h.data.size());
  return out;
}

const char* TypeName(GeomType type) {
  switch (type) {
    case GeomType::kBox:
      return "box";
    case GeomType::kSphere:
      return "sphere";
    case GeomType::kCapsule:
      return "capsule";
    case GeomType::kCylinder:
      return "cylinder";
    case GeomType::kEllipsoid:
      return "ellipsoid";
    case GeomType::kMesh:
      return "mesh";
    case GeomType::kHfield:
      return "hfield";
  }
  return "box";
}

void AppendMesh(std::string& out, std::map<std::string, std::string>& files, const MeshAsset& m) {
  out += "\n    <mesh name=\"" + m.name + "\"";
  if (m.as_file) {
    const std::string file = m.name + ".msh";
    files[file] = MshBytes(m);
    out += " file=\"" + file + "\"/>";
    return;
  }
  out += " vertex=\"";
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    if (i) out += ' ';
    AppendVector(out, m.vertices[i]);
  }
  out += '"';
  if (!m.faces.empty()) {
    out += " face=\"";
    for (size_t i = 0; i < m.faces.size(); ++i) {
      if (i) out += ' ';
      AppendVector(out, m.faces[i]);
    }
    out += '"';
  }
  if (!m.texcoords.empty()) {
    out += " texcoord=\"";
    for (size_t i = 0; i < m.texcoords.size(); ++i) {
      if (i) out += ' ';
      AppendVector(out, m.texcoords[i]);
    }
    out += '"';
  }
  out += "/>";
}

void AppendGeom(std::string& out, const Geom& g) {
  out += "\n    <geom name=\"" + g.name + "\" type=\"" + TypeName(g.type) + "\"";
  if (g.type == GeomType::kMesh) out += " mesh=\"" + g.asset + "\"";
  if (g.type == GeomType::kHfield) out += " hfield=\"" + g.asset + "\"";
  if (g.type != GeomType::kMesh && g.type != GeomType::kHfield) {
    out += " size=\"";
    const int n = (g.type == GeomType::kSphere)                                     ? 1
                  : (g.type == GeomType::kCapsule || g.type == GeomType::kCylinder) ? 2
                                                                                    : 3;
    AppendVector(out, g.size.head(n).eval());
    out += '"';
  }
  out += " pos=\"";
  AppendVector(out, g.pos);
  out += '"';
  if (g.quat.coeffs() != Eigen::Quaterniond::Identity().coeffs()) {
    out += " quat=\"";
    AppendVector(out, Eigen::Vector4d(g.quat.w(), g.quat.x(), g.quat.y(), g.quat.z()));
    out += '"';
  }
  if (!g.material.empty()) out += " material=\"" + g.material + "\"";
  if (!g.collide) out += " contype=\"0\" conaffinity=\"0\"";
  if (!g.visible)
    out += " group=\"" + std::to_string(kCollisionOnlyGroup) + "\" rgba=\".4 .5 .9 .4\"";
  out += "/>";
}

}  // namespace

sim::WorldMjcf ToWorldMjcf(const Scene& scene) {
  sim::WorldMjcf world;
  world.files = scene.files;
  std::string& a = world.assets;
  // uniform texture mapping: texgen repeats a texture every 2 / texrepeat metres
  const std::string repeat = NumberText(2.0 / scene.texture_period);
  for (const Texture& t : scene.textures) {
    a += "\n    <texture name=\"" + t.name + "\" type=\"2d\" file=\"" + t.file + "\"/>";
  }
  // matte: specular highlights differ between the two stereo views and break matching
  for (const Material& m : scene.materials) {
    a += "\n    <material name=\"" + m.name + "\" texture=\"" + m.texture +
         "\" texuniform=\"true\" texrepeat=\"" + repeat + " " + repeat +
         "\" specular=\"0\" shininess=\"0\" rgba=\"";
    AppendVector(a, m.rgba);
    a += "\"/>";
  }
  for (const HfieldAsset& h : scene.hfields) {
    const std::string file = h.name + ".bin";
    world.files[file] = HfieldBytes(h);
    a += "\n    <hfield name=\"" + h.name + "\" file=\"" + file + "\" size=\"";
    AppendVector(a, Eigen::Vector4d(h.half_x, h.half_y, h.size_z, h.base_z));
    a += "\"/>";
  }
  for (const MeshAsset& m : scene.meshes) AppendMesh(a, world.files, m);

  std::string& w = world.worldbody;
  w += "\n    <light name=\"sun\" directional=\"true\" pos=\"0 0 80\" dir=\"0.25 0.15 -1\""
       " diffuse=\".7 .7 .67\" ambient=\".35 .35 .37\" specular=\"0 0 0\" castshadow=\"false\"/>";
  const StaticLayout layout = GroupStaticGeoms(scene);
  for (int i : layout.world_geoms) AppendGeom(w, scene.geoms[i]);
  for (const StaticBody& body : layout.bodies) {
    // a static body's mass means nothing, but mujoco wants one (a visual-only body has none)
    w += "\n    <body name=\"" + body.name +
         "\">\n      <inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/>";
    for (int i : body.geoms) AppendGeom(w, scene.geoms[i]);
    w += "\n    </body>";
  }
  for (const auto& [a, b] : layout.excludes) {
    world.contact += "\n    <exclude body1=\"" + a + "\" body2=\"" + b + "\"/>";
  }
  return world;
}

}  // namespace lander::worlds
