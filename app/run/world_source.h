#pragma once

#include <stdexcept>
#include <utility>

#include "app/scenario/scenario.h"
#include "worlds/generator.h"

namespace lander::run {

// a mesh or mjcf world file that cannot be used. the diagnostic is at the file's own line when
// mujoco names one, else where the scenario names the file
class WorldFileError : public std::invalid_argument {
 public:
  explicit WorldFileError(scenario::Diagnostic d)
      : std::invalid_argument(d.ToString()), diagnostic(std::move(d)) {}
  scenario::Diagnostic diagnostic;
};

// the world a scenario names: a generated preset, the ground around an imported mesh, or the
// <asset> and <worldbody> children of a MuJoCo document (the files it names go into the world's
// virtual file system). throws WorldFileError for a bad mesh or mjcf file
worlds::World BuildWorld(const scenario::WorldSource& source);

// the world of an MJCF document in memory; dir resolves the file="..." attributes, what names
// the document in messages. throws std::invalid_argument
sim::WorldMjcf WorldFromMjcf(const std::string& xml, const std::string& dir,
                             const std::string& what);

}  // namespace lander::run
