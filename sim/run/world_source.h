#pragma once

#include "sim/scenario/scenario.h"
#include "worlds/generator.h"

namespace lander::run {

// the world a scenario names: a generated preset, the ground around an imported mesh, or the
// <asset> and <worldbody> children of a MuJoCo document (the files it names go into the world's
// virtual file system). throws std::invalid_argument naming the file or field for bad input
worlds::World BuildWorld(const scenario::WorldSource& source);

// the world of an MJCF document in memory; dir resolves the file="..." attributes, what names
// the document in messages. throws std::invalid_argument
sim::WorldMjcf WorldFromMjcf(const std::string& xml, const std::string& dir,
                             const std::string& what);

}  // namespace lander::run
