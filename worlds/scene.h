#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace lander::worlds {

// a triangle mesh asset. without faces mujoco takes the convex hull of the vertices, which is
// what collision pieces want; with faces and texcoords it is a rendered surface.
struct MeshAsset {
  std::string name;
  std::vector<Eigen::Vector3f> vertices;   // m, in the mesh frame
  std::vector<Eigen::Vector2f> texcoords;  // empty or one per vertex (texture repeats)
  std::vector<Eigen::Vector3i> faces;      // counter-clockwise seen from outside
  bool as_file = false;  // a binary .msh file beside world.xml instead of inline text (big meshes)
};

// a mujoco heightfield: elevation z(x, y) = pos.z + data * size_z over [-half_x, half_x] x
// [-half_y, half_y] around the geom; row 0 is the southern edge (y = -half_y), columns run east
struct HfieldAsset {
  std::string name;
  int nrow = 0, ncol = 0;
  std::vector<float> data;  // nrow * ncol, normalised to [0, 1]
  double half_x = 0, half_y = 0;
  double size_z = 1;    // m, elevation of data = 1 above the geom origin
  double base_z = 0.5;  // m, depth of the solid base below the geom origin
};

enum class GeomType { kBox, kSphere, kCapsule, kCylinder, kEllipsoid, kMesh, kHfield };

// one static geom of the world. mujoco sizes: box/ellipsoid half-extents; sphere radius;
// capsule and cylinder radius and half-length along the local z axis
struct Geom {
  std::string name;
  GeomType type = GeomType::kBox;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();  // m, in W
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::string asset;     // mesh or hfield name
  std::string material;  // "" for none
  bool collide = true;   // false: visual only (contype = conaffinity = 0)
  bool visible = true;   // false: collision only, in geom group 3 (hidden by default)
};

struct Material {
  std::string name;
  std::string texture;  // texture name
  Eigen::Vector4d rgba{1, 1, 1, 1};
};

// a 2d texture held as an image file (png bytes) under files[file]
struct Texture {
  std::string name;
  std::string file;
};

// the world as a list of assets and static geoms, before it is written as mjcf
struct Scene {
  std::vector<Texture> textures;
  std::vector<Material> materials;
  std::vector<MeshAsset> meshes;
  std::vector<HfieldAsset> hfields;
  std::vector<Geom> geoms;
  std::map<std::string, std::string> files;  // bare file name -> bytes
  double texture_period = 4.0;  // m, one repeat of every texture on primitives and hfields

  const MeshAsset* FindMesh(const std::string& name) const;
  const HfieldAsset* FindHfield(const std::string& name) const;
};

}  // namespace lander::worlds
