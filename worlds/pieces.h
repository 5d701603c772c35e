#pragma once

#include <Eigen/Geometry>

#include "core/random_stream.h"
#include "worlds/polytope.h"

namespace lander::worlds {

// the loose pieces every generator drops: their shape and how they come to lie

// a piece lying on its broad face (thin local z up) with some tilt, or tumbled anyhow
Eigen::Quaterniond PieceAttitude(RandomStream& rng);

// a box chipped by a few random planes through its corners: a concrete chunk or a stone
Planes ChippedBox(RandomStream& rng, const Eigen::Vector3d& half);

}  // namespace lander::worlds
