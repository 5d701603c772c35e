#pragma once

#include <filesystem>
#include <string>

#include "sim/world_mjcf.h"

namespace lander::worlds {

// a complete mjcf document of the world alone, which mujoco's own loader (and its viewer) reads
// as is when the files sit beside it
std::string WorldDocument(const sim::WorldMjcf& world, const std::string& model_name = "world");

// writes dir/world.xml and every file the world names beside it (creating dir); throws
// std::runtime_error naming the path that could not be written
void WriteWorldDocument(const sim::WorldMjcf& world, const std::filesystem::path& dir);

// writes bytes to a file, throwing std::runtime_error naming the file on failure
void WriteFile(const std::filesystem::path& path, const std::string& bytes);

}  // namespace lander::worlds
