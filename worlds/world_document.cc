#include "worlds/world_document.h"

#include <fstream>
#include <stdexcept>

namespace lander::worlds {

std::string WorldDocument(const sim::WorldMjcf& world, const std::string& model_name) {
  // the world has no moving bodies; extent and clip planes suit a viewer over a 60 m area
  return "<mujoco model=\"" + model_name +
         "\">\n"
         "  <compiler angle=\"radian\"/>\n"
         "  <statistic extent=\"40\" center=\"0 0 0\"/>\n"
         "  <visual>\n"
         "    <map znear=\"0.001\" zfar=\"10\"/>\n"
         "  </visual>\n"
         "  <asset>" +
         world.assets + "\n  </asset>\n  <worldbody>" + world.worldbody +
         "\n  </worldbody>\n  <contact>" + world.contact + "\n  </contact>\n</mujoco>\n";
}

void WriteFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot write the file");
}

void WriteWorldDocument(const sim::WorldMjcf& world, const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw std::runtime_error(dir.string() + ": cannot create the directory: " + error.message());
  WriteFile(dir / "world.xml", WorldDocument(world));
  for (const auto& [name, bytes] : world.files) WriteFile(dir / name, bytes);
}

}  // namespace lander::worlds
