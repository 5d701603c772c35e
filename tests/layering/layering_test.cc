// the order of the house (docs/architecture.md): core -> autonomy (msgs first) -> sim ->
// worlds, render -> app. reads every #include and every link of the source tree, so a change that
// reaches upward fails here, and fails loudly when it reads nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = LANDER_SOURCE_DIR;

// the layers, lowest first. worlds and render share a rank: siblings that never include each other
struct Layer {
  std::string folder;  // top-level folder, or autonomy/msgs
  int rank;
};
const std::vector<Layer> kLayers = {
    {"core", 0},   {"autonomy/msgs", 1}, {"autonomy", 2}, {"sim", 3},
    {"worlds", 4}, {"render", 4},        {"app", 5},
};

// the layer a repository path belongs to (the longest folder that prefixes it); none for tests/,
// tools/, third-party headers
std::optional<Layer> LayerOf(const std::string& path) {
  std::optional<Layer> best;
  for (const Layer& layer : kLayers) {
    if (path.rfind(layer.folder + "/", 0) == 0 &&
        (!best || layer.folder.size() > best->folder.size())) {
      best = layer;
    }
  }
  return best;
}

// may code in `from` use `to`? lower ranks always; the same folder (its own sub-modules); never a
// sibling of the same rank, never upward
bool MayUse(const Layer& from, const Layer& to) {
  if (from.folder == to.folder) return true;
  if (from.folder == "autonomy" && to.folder == "autonomy/msgs") return true;
  return to.rank < from.rank;
}

std::string Relative(const fs::path& p) { return fs::relative(p, kRoot).generic_string(); }

std::vector<fs::path> SourcesUnder(const std::string& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kRoot / folder)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".h" || ext == ".cc")) files.push_back(entry.path());
  }
  return files;
}

struct Include {
  std::string file;  // relative path of the including file
  int line;
  std::string target;  // what it includes, as written
  bool quoted;         // "..." (ours) rather than <...>
};

std::vector<Include> IncludesOf(const fs::path& file) {
  static const std::regex kInclude(R"(^\s*#\s*include\s*([<"])([^">]+)[">])");
  std::vector<Include> out;
  std::ifstream in(file);
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    std::smatch m;
    if (std::regex_search(text, m, kInclude)) {
      out.push_back({Relative(file), line, m[2].str(), m[1].str() == "\""});
    }
  }
  return out;
}

// every layer's sources, read once
struct Tree {
  int files = 0;
  std::vector<Include> includes;
};

const Tree& ReadTree() {
  static const Tree tree = [] {
    Tree t;
    for (const std::string folder : {"core", "autonomy", "sim", "worlds", "render", "app"}) {
      for (const fs::path& file : SourcesUnder(folder)) {
        ++t.files;
        for (Include& include : IncludesOf(file)) t.includes.push_back(std::move(include));
      }
    }
    return t;
  }();
  return tree;
}

TEST(Layering, ReadsTheWholeTree) {
  const Tree& tree = ReadTree();
  // hundreds of files with thousands of includes: reading nothing must never pass as "no leaks"
  ASSERT_GT(tree.files, 200) << "found almost no sources under " << kRoot;
  ASSERT_GT(tree.includes.size(), 1000u);
  for (const std::string folder :
       {"core", "autonomy/msgs", "autonomy", "sim", "worlds", "render", "app"}) {
    EXPECT_FALSE(SourcesUnder(folder).empty()) << folder << "/ has no sources";
  }
}

TEST(Layering, NothingIncludesUpward) {
  std::ostringstream leaks;
  int ours = 0;
  for (const Include& include : ReadTree().includes) {
    if (!include.quoted) continue;
    ++ours;
    const std::optional<Layer> from = LayerOf(include.file);
    ASSERT_TRUE(from) << include.file;
    if (include.target.rfind("tests/", 0) == 0) {
      leaks << include.file << ":" << include.line << " includes test code " << include.target
            << "\n";
      continue;
    }
    const std::optional<Layer> to = LayerOf(include.target);
    if (!to) {
      leaks << include.file << ":" << include.line << " includes \"" << include.target
            << "\", which is in no layer\n";
    } else if (!MayUse(*from, *to)) {
      leaks << include.file << ":" << include.line << " (" << from->folder << ") includes "
            << include.target << " (" << to->folder << ")\n";
    }
  }
  EXPECT_GT(ours, 500);
  EXPECT_EQ(leaks.str(), "") << "includes against the order of the house:\n" << leaks.str();
}

TEST(Layering, AutonomyIncludesNoSimulatorOrGl) {
  // the stack that would fly: no mujoco, no gl, no osmesa, whatever the include style
  static const std::regex kForbidden(R"(^(mujoco/|GL/|osmesa|EGL/))");
  std::ostringstream leaks;
  int autonomy_includes = 0;
  for (const Include& include : ReadTree().includes) {
    if (include.file.rfind("autonomy/", 0) != 0) continue;
    ++autonomy_includes;
    if (std::regex_search(include.target, kForbidden)) {
      leaks << include.file << ":" << include.line << " includes " << include.target << "\n";
    }
  }
  EXPECT_GT(autonomy_includes, 300);
  EXPECT_EQ(leaks.str(), "") << leaks.str();
}

// lander_add_module(NAME ...) and add_library(lander_NAME ...) define targets; every lander::NAME
// or lander_NAME named in a CMakeLists.txt under a layer is a link of that layer
struct Links {
  std::map<std::string, Layer> defined;  // target name -> the layer that defines it
  std::vector<std::pair<std::string, std::string>> uses;  // (CMakeLists.txt, target used)
};

Links ReadLinks() {
  static const std::regex kModule(R"(lander_add_module\(\s*(\w+))");
  static const std::regex kLibrary(R"(add_library\(\s*lander_(\w+)\s+(STATIC|SHARED|INTERFACE))");
  static const std::regex kUse(R"(\blander(?:::|_)(\w+))");
  Links links;
  for (const Layer& layer : kLayers) {
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / layer.folder)) {
      if (entry.path().filename() != "CMakeLists.txt") continue;
      const std::string file = Relative(entry.path());
      if (LayerOf(file)->folder != layer.folder) continue;  // counted under its own layer
      std::ifstream in(entry.path());
      std::string text((std::istreambuf_iterator<char>(in)), {});
      // comments name targets too ("lander_bench first"): drop them
      text = std::regex_replace(text, std::regex("#[^\n]*"), "");
      for (const std::regex* def : {&kModule, &kLibrary}) {
        for (std::sregex_iterator it(text.begin(), text.end(), *def), end; it != end; ++it) {
          links.defined.emplace((*it)[1].str(), layer);
        }
      }
      for (std::sregex_iterator it(text.begin(), text.end(), kUse), end; it != end; ++it) {
        links.uses.emplace_back(file, (*it)[1].str());
      }
    }
  }
  return links;
}

TEST(Layering, NoLibraryLinksOneAboveIt) {
  const Links links = ReadLinks();
  ASSERT_GT(links.defined.size(), 15u) << "found almost no module targets";
  ASSERT_GT(links.uses.size(), 50u);
  std::ostringstream leaks;
  for (const auto& [file, target] : links.uses) {
    const Layer from = *LayerOf(file);
    const auto to = links.defined.find(target);
    if (to == links.defined.end()) continue;  // a helper name such as lander_ompl_library
    if (!MayUse(from, to->second)) {
      leaks << file << " (" << from.folder << ") links lander::" << target << " ("
            << to->second.folder << ")\n";
    }
  }
  EXPECT_EQ(leaks.str(), "") << "links against the order of the house:\n" << leaks.str();
}

}  // namespace
