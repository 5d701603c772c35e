#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "worlds/scene.h"
#include "worlds/world_spec.h"

namespace lander::worlds {

// the ground heightfield: rubble mounds and fine noise, flat at z = 0 on the launch pad.
// heights are those of mujoco's own triangulation of the heightfield, so what is stacked on the
// ground here rests on what mujoco collides with
class Ground {
 public:
  // from a grid of heights (m), row 0 at y = y0, columns from x = x0, spacing cell
  Ground(std::vector<float> heights, int rows, int cols, double x0, double y0, double cell);

  double Height(double x, double y) const;  // m; clamped to the grid's edge outside it
  Eigen::AlignedBox2d Area() const;         // m, from the first sample to the last
  // the heightfield, added to the scene as one field named `name` that collides and, when it
  // is visible and bigger than a tile, is drawn as square tiles at least kTileSide across
  // instead, each its own visual-only hfield asset and geom named name_ROW_COL. tiles share their
  // border samples, so the drawn surface is the same across a seam as within a tile and the same
  // as the field's; a tile out of a camera's view is not drawn
  void AddTo(Scene& scene, const std::string& name, const std::string& material,
             bool visible) const;
  static constexpr double kTileSide = 8.0;  // m, least side of a tile
  // most tiles: each is a file in mujoco's virtual file system, which holds 2000
  static constexpr double kMaxTiles = 1200;

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double cell() const { return cell_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  const std::vector<float>& heights() const { return heights_; }

 private:
  // the tile of samples rows r0..r1 and columns c0..c1
  void AddTile(Scene& scene, const std::string& name, const std::string& material, bool visible,
               bool collide, int r0, int r1, int c0, int c1) const;

  std::vector<float> heights_;
  int rows_, cols_;
  double x0_, y0_, cell_;
};

// the procedural ground of a spec
Ground MakeGround(const WorldSpec& spec);

}  // namespace lander::worlds
