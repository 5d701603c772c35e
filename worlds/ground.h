#pragma once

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
  // the hfield asset and its geom, added to the scene
  void AddTo(Scene& scene, const std::string& name, const std::string& material,
             bool visible) const;

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double cell() const { return cell_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  const std::vector<float>& heights() const { return heights_; }

 private:
  std::vector<float> heights_;
  int rows_, cols_;
  double x0_, y0_, cell_;
};

// the procedural ground of a spec
Ground MakeGround(const WorldSpec& spec);

}  // namespace lander::worlds
