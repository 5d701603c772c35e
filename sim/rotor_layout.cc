#include "sim/rotor_layout.h"

#include <cmath>

namespace lander::sim {

RotorLayout RotorLayout::QuadX(double arm_length) {
  const double a = arm_length / std::sqrt(2.0);
  RotorLayout layout;
  layout.position_B = {Eigen::Vector2d(a, -a), Eigen::Vector2d(-a, a), Eigen::Vector2d(a, a),
                       Eigen::Vector2d(-a, -a)};
  layout.reaction_sign = {-1.0, -1.0, 1.0, 1.0};
  return layout;
}

}  // namespace lander::sim
