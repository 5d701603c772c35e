#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/scenario/scenario.h"
#include "app/scenario/yaml_tree.h"

namespace lander::scenario {

// what the walk over the file fills: the scenario, plus the few file-level values that become
// options only once the whole file is read (the trigger, the wind as speed and direction)
struct Draft {
  Scenario scenario;
  double trigger_time = 60.0;  // s
  std::optional<int> trigger_site;
  Eigen::Vector3d trigger_point = Eigen::Vector3d::Zero();  // m
  StructureTarget target;  // mission.trigger.target (kind none: not given)
  double wind_speed = 0.0;                                  // m/s
  double wind_direction_deg = 0.0;                          // deg
  double wind_vertical = 0.0;                               // m/s
  std::string mesh_file;                                    // as written in the file
  std::string mjcf_file;
  std::set<std::string> given;  // the leaf paths the file (or --set) gave
};

// one key of the schema that holds a value
struct Leaf {
  std::string path;          // in the file, e.g. "sensors.gps.sigma_horizontal"
  std::string options_path;  // in the Draft, e.g. "scenario.sim.gps.sigma_horizontal"
  std::string type;          // for the docs: "number", "integer", "[x, y, z]", "one of ..."
  std::string unit;
  std::string range;  // for the docs
  std::string doc;
  int phase = 1;  // 0: presets and the world's kind, applied before everything else
  // sets the value; "" or what is wrong with its type
  std::function<std::string(const Value&, Draft&)> set;
  // copies the field back from a draft with the defaults (after the presets)
  std::function<void(Draft&, const Draft&)> reset;
  std::function<std::string(const Draft&)> show;  // the value as YAML text
};

class Schema {
 public:
  static const Schema& Get();

  const std::vector<Leaf>& leaves() const { return leaves_; }
  const Leaf* FindLeaf(const std::string& path) const;
  bool IsSection(const std::string& path) const;  // "" is the root
  // the names directly below a section
  std::vector<std::string> Children(const std::string& section) const;
  // a section that may be written as a scalar, meaning its key `shorthand`: "detector: px4"
  std::optional<std::string> Shorthand(const std::string& section) const;
  // the leaf whose options path is the longest prefix of `options_path` ("a.b[2].c" matches
  // "a.b"), or nullptr
  const Leaf* FindByOptionsPath(const std::string& options_path) const;
  // one-line description of a section, for the docs
  std::string SectionDoc(const std::string& section) const;

  // filled by the declarations in schema_keys.cc
  void AddLeaf(Leaf leaf);
  void AddSection(const std::string& path, const std::string& doc,
                  const std::string& shorthand = "");

 private:
  std::vector<Leaf> leaves_;
  std::vector<std::pair<std::string, std::string>> sections_;  // path, doc
  std::vector<std::pair<std::string, std::string>> shorthands_;
};

void DeclareKeys(Schema& schema);  // schema_keys.cc

}  // namespace lander::scenario
