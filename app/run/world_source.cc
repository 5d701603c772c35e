#include "app/run/world_source.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "sim/mujoco_model.h"
#include "worlds/imported_mesh.h"
#include "worlds/mesh_import.h"
#include "worlds/world_document.h"

namespace lander::run {
namespace {

std::string ReadFile(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(what + ": cannot read '" + path.string() + "'");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// the text between <tag ...> and </tag>, every occurrence joined; "" for none or <tag/>
std::string Children(const std::string& xml, const std::string& tag, const std::string& what) {
  std::string out;
  size_t at = 0;
  while (true) {
    size_t open = xml.find("<" + tag, at);
    if (open == std::string::npos) break;
    const char after = open + tag.size() + 1 < xml.size() ? xml[open + tag.size() + 1] : '\0';
    if (after != '>' && after != ' ' && after != '\t' && after != '\n' && after != '\r' &&
        after != '/') {
      at = open + 1;  // <assetfoo>: not this tag
      continue;
    }
    const size_t head_end = xml.find('>', open);
    if (head_end == std::string::npos) throw std::invalid_argument(what + ": unclosed <" + tag);
    if (xml[head_end - 1] == '/') {  // <tag/>
      at = head_end + 1;
      continue;
    }
    const size_t close = xml.find("</" + tag + ">", head_end);
    if (close == std::string::npos) {
      throw std::invalid_argument(what + ": <" + tag + "> is never closed");
    }
    out += xml.substr(head_end + 1, close - head_end - 1);
    at = close + tag.size() + 3;
  }
  return out;
}

// every file="..." becomes its bare name, with the file's bytes in the virtual file system
void CollectFiles(std::string& fragment, const std::filesystem::path& dir, const std::string& what,
                  std::map<std::string, std::string>& files) {
  const std::string key = "file=\"";
  for (size_t at = fragment.find(key); at != std::string::npos; at = fragment.find(key, at)) {
    const size_t begin = at + key.size();
    const size_t end = fragment.find('"', begin);
    if (end == std::string::npos) throw std::invalid_argument(what + ": unterminated file=\"");
    const std::filesystem::path written = fragment.substr(begin, end - begin);
    const std::filesystem::path path = written.is_absolute() ? written : dir / written;
    const std::string bare = path.filename().string();
    if (!files.count(bare))
      files[bare] = ReadFile(path, what + ": file=\"" + written.string() + "\"");
    fragment.replace(begin, end - begin, bare);
    at = begin + bare.size();
  }
}

// the problem at the place the scenario names the world file
WorldFileError NamedInScenario(const scenario::WorldSource& source, const std::string& key,
                               const std::string& message) {
  scenario::Diagnostic d = source.named_at;
  d.message = key + ": " + message;
  return WorldFileError(std::move(d));
}

// mujoco's error for the document compiled on its own (the vehicle not added), at the line it
// names in the document's own text; nullopt when it compiles or names no line
std::optional<scenario::Diagnostic> MjcfErrorInItsFile(std::string xml, const std::string& dir,
                                                       const std::string& path) {
  std::map<std::string, std::string> files;
  try {
    CollectFiles(xml, dir, path, files);  // same-line edits: line numbers stay
    sim::LoadMjcf(xml, files, path);
    return std::nullopt;
  } catch (const std::exception& e) {
    std::string message = e.what();
    if (message.rfind(path + ": ", 0) == 0) message.erase(0, path.size() + 2);
    std::smatch line_match;
    if (!std::regex_search(message, line_match, std::regex("line ([0-9]+)"))) return std::nullopt;
    const int line = std::stoi(line_match[1].str());
    // the element mujoco names starts at the line's first non-blank character
    std::istringstream lines(xml);
    std::string text;
    for (int i = 0; i < line && std::getline(lines, text); ++i) {
    }
    const size_t first = text.find_first_not_of(" \t");
    // one line: mujoco's message spans several
    message = std::regex_replace(message, std::regex("\\s*\n\\s*"), "; ");
    while (!message.empty() && (message.back() == ' ' || message.back() == ';')) message.pop_back();
    return scenario::Diagnostic{path, line, first == std::string::npos ? 1 : int(first) + 1,
                                message};
  }
}

}  // namespace

sim::WorldMjcf WorldFromMjcf(const std::string& xml, const std::string& dir,
                             const std::string& what) {
  if (xml.find("<mujoco") == std::string::npos) {
    throw std::invalid_argument(what + ": not a MuJoCo document (no <mujoco> element)");
  }
  sim::WorldMjcf world;
  world.assets = Children(xml, "asset", what);
  world.worldbody = Children(xml, "worldbody", what);
  world.contact = Children(xml, "contact", what);  // the excludes of a world `lander world` wrote
  if (world.worldbody.find("<geom") == std::string::npos &&
      world.worldbody.find("<body") == std::string::npos) {
    throw std::invalid_argument(what + ": the <worldbody> has no geoms: no ground to land on");
  }
  CollectFiles(world.assets, dir, what, world.files);
  CollectFiles(world.worldbody, dir, what, world.files);
  // compile the world alone now, so a broken document is bad input and not an internal error
  try {
    sim::LoadMjcf(worlds::WorldDocument(world), world.files, what);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  return world;
}

worlds::World BuildWorld(const scenario::WorldSource& source) {
  using Kind = scenario::WorldSource::Kind;
  switch (source.kind) {
    case Kind::kPreset:
      return worlds::Generate(source.spec);
    case Kind::kMesh: {
      try {
        const worlds::TriangleMesh mesh = worlds::LoadMesh(source.mesh_path, source.mesh_load);
        return worlds::WorldAroundMesh(mesh, source.mesh_as_terrain, source.mesh_placement,
                                       source.spec);
      } catch (const std::exception& e) {
        throw NamedInScenario(source, "world.mesh.file", e.what());
      }
    }
    case Kind::kMjcf: {
      const std::filesystem::path path(source.mjcf_path);
      const std::string dir = path.parent_path().string();
      std::string xml;
      worlds::World world;
      try {
        xml = ReadFile(path, source.mjcf_path);
        world.mjcf = WorldFromMjcf(xml, dir, source.mjcf_path);
      } catch (const std::exception& e) {
        if (auto d = MjcfErrorInItsFile(xml, dir, source.mjcf_path)) throw WorldFileError(*d);
        throw NamedInScenario(source, "world.mjcf.file", e.what());
      }
      world.area = source.mjcf_area;
      return world;
    }
  }
  throw std::invalid_argument("world: unknown kind");
}

}  // namespace lander::run
