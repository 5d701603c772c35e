#include "sim/world_mjcf.h"

namespace lander::sim {

WorldMjcf FlatWorld() {
  WorldMjcf world;
  world.assets = R"(
    <texture name="ground_checker" type="2d" builtin="checker" rgb1=".45 .42 .38" rgb2=".30 .28 .25"
             width="512" height="512"/>
    <material name="ground" texture="ground_checker" texrepeat="40 40"/>)";
  world.worldbody = R"(
    <light name="sun" directional="true" pos="0 0 50" dir="0.3 0.2 -1" castshadow="false"/>
    <geom name="ground" type="plane" size="0 0 1" material="ground"/>)";
  return world;
}

}  // namespace lander::sim
