// LoadScenario: YAML tree -> --set overrides -> presets -> every other key -> derived options ->
// each Options::Validate(), every problem reported with the place in the file it comes from
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <tuple>

#include "app/scenario/schema.h"
#include "app/scenario/set_override.h"
#include "app/scenario/structure_target.h"
#include "app/scenario/yaml_tree.h"
#include "worlds/generator.h"
#include "worlds/world_spec.h"

namespace lander::scenario {
namespace {

constexpr double kForever = 1e9;  // s, the end of a link loss that never recovers

class Loader {
 public:
  Loader(std::string file, std::vector<Diagnostic>* diagnostics)
      : file_(std::move(file)), diagnostics_(diagnostics) {}

  std::optional<Scenario> Load(Value& root, const std::vector<std::string>& sets,
                               std::optional<uint64_t> seed) {
    if (root.kind == Value::Kind::kNull) {
      Error(root.location,
            "the file is empty: expected a mapping of scenario keys (see "
            "scenarios/README.md)");
      return std::nullopt;
    }
    if (root.kind != Value::Kind::kMapping) {
      Error(root.location, "wrong type: a scenario is a mapping of keys, got " + root.KindName());
      return std::nullopt;
    }
    ExpandShorthands(root, "");
    for (size_t i = 0; i < sets.size(); ++i) {
      ApplySetOverride(root, sets[i], static_cast<int>(i), diagnostics_);
    }
    root_location_ = root.location;
    ApplyPresets(root);
    base_ = draft_;
    Walk(root, "");
    Derive();
    ValidateAll();
    if (!diagnostics_->empty()) return std::nullopt;
    if (seed) {
      ApplyRandomize(draft_.scenario, *seed);
      ValidateRandomized(*seed);
      if (!diagnostics_->empty()) return std::nullopt;
    }
    ResolveStructureTarget();
    if (!diagnostics_->empty()) return std::nullopt;
    return draft_.scenario;
  }

 private:
  void Error(const Location& where, const std::string& message) {
    diagnostics_->push_back(At(where, message));
  }

  const Value* Lookup(const Value& root, const std::string& path) const {
    const Value* node = &root;
    size_t begin = 0;
    while (node) {
      const size_t dot = path.find('.', begin);
      node = node->IsMapping() ? node->Find(path.substr(begin, dot - begin)) : nullptr;
      if (dot == std::string::npos) break;
      begin = dot + 1;
    }
    return node;
  }

  void SetLeaf(const Leaf& leaf, const Value& value) {
    located_[leaf.path] = &value;
    draft_.given.insert(leaf.path);
    const std::string error = leaf.set(value, draft_);
    if (error.empty()) return;
    Error(value.location, "wrong type: " + leaf.path + ": " + error);
    rejected_.insert(leaf.path);
  }

  // phase 0, in the schema's order: presets fill whole structs before any single field
  void ApplyPresets(const Value& root) {
    for (const Leaf& leaf : Schema::Get().leaves()) {
      if (leaf.phase != 0) continue;
      if (const Value* value = Lookup(root, leaf.path)) SetLeaf(leaf, *value);
    }
    // the world's kind decides the preset under an imported mesh
    const Value* mesh = Lookup(root, "world.mesh");
    const Value* mjcf = Lookup(root, "world.mjcf");
    WorldSource& world = draft_.scenario.world;
    if (mesh) {
      world.kind = WorldSource::Kind::kMesh;
      if (!draft_.given.count("world.preset")) {
        world.preset = "flat_control";
        world.spec = worlds::Preset("flat_control");
      }
    }
    if (mjcf) {
      world.kind = WorldSource::Kind::kMjcf;
      if (mesh) Error(mjcf->key_location, "world.mjcf and world.mesh exclude each other");
      if (draft_.given.count("world.preset")) {
        Error(located_["world.preset"]->location,
              "world.preset has no meaning with world.mjcf (the file is the whole world)");
      }
    }
  }

  // phase 1: every key, in file order
  void Walk(const Value& node, const std::string& section) {
    const Schema& schema = Schema::Get();
    section_located_[section] = &node;
    for (const auto& [key, value] : node.entries) {
      const std::string path = section.empty() ? key : section + "." + key;
      if (const Leaf* leaf = schema.FindLeaf(path)) {
        if (leaf->phase != 0) SetLeaf(*leaf, value);
      } else if (schema.IsSection(path)) {
        if (value.kind == Value::Kind::kMapping) {
          Walk(value, path);
        } else if (value.kind == Value::Kind::kNull) {
          section_located_[path] = &value;
        } else {
          Error(value.location, "wrong type: " + path +
                                    " is a section: expected a mapping of its keys, got " +
                                    value.KindName());
        }
      } else {
        Error(value.key_location, UnknownKeyMessage(section, key));
      }
    }
  }

  // the location for a problem with a leaf: its value if given, else its nearest given section
  Location Where(const std::string& leaf_path, const std::string& suffix = "") const {
    if (auto it = located_.find(leaf_path); it != located_.end()) {
      const Value& v = *it->second;
      // "[i]" of a list points at its element
      if (suffix.size() > 2 && suffix[0] == '[' && v.kind == Value::Kind::kSequence) {
        const size_t i = std::strtoul(suffix.c_str() + 1, nullptr, 10);
        if (i < v.items.size()) return v.items[i].location;
      }
      return v.location;
    }
    for (std::string p = leaf_path; !p.empty();) {
      const size_t dot = p.rfind('.');
      p = dot == std::string::npos ? "" : p.substr(0, dot);
      if (auto it = section_located_.find(p); it != section_located_.end() && !p.empty()) {
        return it->second->key_location;
      }
    }
    return root_location_;
  }

  void Derive() {
    Scenario& s = draft_.scenario;
    const std::filesystem::path file(file_);
    if (s.name.empty()) s.name = file.stem().string();
    s.file = file_;
    s.sim.seed = s.seed;

    // wind as speed and direction (what a sweep varies) into the mean wind vector
    if (draft_.wind_speed < 0.0) {
      Error(Where("wind.speed"), "out of range: wind.speed = " + Number(draft_.wind_speed) +
                                     ": must be >= 0 (direction_deg gives the direction)");
    }
    const double direction = draft_.wind_direction_deg * std::numbers::pi / 180.0;
    s.sim.wind.steady_W =
        Eigen::Vector3d(draft_.wind_speed * std::cos(direction),
                        draft_.wind_speed * std::sin(direction), draft_.wind_vertical);

    // the landing signal
    if (draft_.trigger_time < 0.0) {
      Error(Where("mission.trigger.time"), "out of range: mission.trigger.time = " +
                                               Number(draft_.trigger_time) + ": must be >= 0");
    }
    if (draft_.trigger_site && *draft_.trigger_site < 0) {
      Error(Where("mission.trigger.site"),
            "out of range: mission.trigger.site = " + std::to_string(*draft_.trigger_site) +
                ": must be >= 0");
    }
    s.planned.reset();
    if (s.trigger == TriggerKind::kPlanned) {
      s.planned = PlannedTrigger{draft_.trigger_time, draft_.trigger_site, draft_.trigger_point,
                                 std::nullopt};
    } else if (s.trigger == TriggerKind::kCommsLoss) {
      s.sim.link.losses.push_back({draft_.trigger_time, kForever});
    }
    DeriveTarget();

    // what the vehicle knows about itself follows the airframe unless given
    if (!draft_.given.count("control.mass")) s.onboard.control.mass = s.sim.vehicle.mass;
    if (!draft_.given.count("mission.energy.mass")) {
      s.onboard.mission.energy.mass = s.sim.vehicle.mass;
    }
    s.onboard.control.landing.gear_height = s.sim.vehicle.gear_height;
    if (!draft_.given.count("planning.touchdown_height")) {
      s.onboard.planning.touchdown_height = s.sim.vehicle.gear_height;
    }
    // the vehicle's own knowledge of itself: its landing gear (where the ground is below the
    // aligned estimate) and its map of the earth's field. never the start pose: it finds that
    // out with GPS, the barometer and the compass
    s.onboard.estimation.alignment.gear_height = s.sim.vehicle.gear_height;
    s.onboard.mission.touchdown_height = s.sim.vehicle.gear_height;
    s.onboard.estimation.alignment.horizontal_field =
        s.sim.mag.field_strength * std::cos(s.sim.mag.inclination_deg * std::numbers::pi / 180.0);
    // the right view costs a second render per frame: only when something reads it
    s.depth.right_view = s.onboard.estimation.use_vo && s.onboard.estimation.vo.point_source ==
                                                            estimation::VoPointSource::kRowSearch;

    // files are relative to the scenario file
    const std::filesystem::path dir = file.parent_path();
    auto resolve = [&](const std::string& written, const std::string& leaf, std::string* out) {
      if (written.empty()) {
        Error(Where(leaf), "missing file: " + leaf + " is required for this kind of world");
        return;
      }
      std::filesystem::path p(written);
      if (p.is_relative()) p = dir / p;
      std::error_code ec;
      const bool exists = std::filesystem::is_regular_file(p, ec);
      if (!exists) {
        Error(Where(leaf), "missing file: " + leaf + ": no such file '" + p.string() + "'");
        return;
      }
      *out = std::filesystem::absolute(p, ec).lexically_normal().string();
      s.world.named_at = At(Where(leaf), "");
    };
    if (s.world.kind == WorldSource::Kind::kMesh) {
      resolve(draft_.mesh_file, "world.mesh.file", &s.world.mesh_path);
    } else if (s.world.kind == WorldSource::Kind::kMjcf) {
      resolve(draft_.mjcf_file, "world.mjcf.file", &s.world.mjcf_path);
    }
  }

  // the designated structure: what goes with which kind; it is resolved against the world later
  void DeriveTarget() {
    Scenario& s = draft_.scenario;
    const StructureTarget& target = draft_.target;
    const std::string t = "mission.trigger.target.";
    // a kind that did not parse has had its message: what would depend on it is unknowable
    if (rejected_.count(t + "kind")) return;
    const bool index = draft_.given.count(t + "index") > 0;
    const bool nearest = draft_.given.count(t + "nearest") > 0;
    if (target.kind == TargetStructureKind::kNone) {
      for (const char* key : {"index", "nearest"}) {
        if (draft_.given.count(t + key)) {
          Error(Where(t + key), "bad target: " + t + key + " needs " + t + "kind");
        }
      }
    } else {
      const std::string kind =
          std::string("mission.trigger.target.kind = ") + ToString(target.kind);
      if (s.trigger != TriggerKind::kPlanned) {
        Error(
            Where(t + "kind"),
            "bad target: " + kind + ": a designated structure needs mission.trigger.kind: planned");
      }
      if (draft_.given.count("mission.trigger.site") ||
          draft_.given.count("mission.trigger.point")) {
        Error(Where(t + "kind"),
              "bad target: " + kind + " excludes mission.trigger.site and mission.trigger.point");
      }
      if (target.kind == TargetStructureKind::kBuilding) {
        if (!index && !nearest) {
          Error(Where(t + "kind"),
                "bad target: " + kind + " needs " + t + "index or " + t + "nearest");
        }
        if (index && nearest) {
          Error(Where(t + "nearest"),
                "bad target: " + kind + " takes " + t + "index or " + t + "nearest, not both");
        }
        draft_.target.building_nearest = nearest;
        if (target.index < 0) {
          Error(Where(t + "index"), "out of range: " + t + "index = " +
                                        std::to_string(target.index) + ": must be >= 0");
        }
      } else {
        if (!nearest) Error(Where(t + "kind"), "bad target: " + kind + " needs " + t + "nearest");
        if (index) {
          Error(Where(t + "index"), "bad target: " + t + "index has no meaning for " + kind +
                                        " (use " + t + "nearest)");
        }
      }
      if (s.planned) s.planned->target = target;
    }
    if (s.success.on_target && !(s.planned && s.planned->target)) {
      Error(Where("success.on_target"),
            "bad target: success.on_target needs a designated structure (mission.trigger.target)");
    }
  }

  // the designated structure against the structures of the world (after randomize: the world
  // seed may change them): generated worlds only
  void ResolveStructureTarget() {
    Scenario& s = draft_.scenario;
    if (!s.planned || !s.planned->target) return;
    const std::string at = "mission.trigger.target.kind";
    if (s.world.kind != WorldSource::Kind::kPreset) {
      Error(Where(at),
            std::string("bad target: mission.trigger.target: the world has no "
                        "structures (") +
                (s.world.kind == WorldSource::Kind::kMesh ? "an imported mesh, world.mesh"
                                                          : "an MJCF file, world.mjcf") +
                "): a designated structure needs a generated world (world.preset)");
      return;
    }
    std::vector<worlds::Structure> structures;
    try {
      structures = worlds::GenerateStructures(s.world.spec);
    } catch (const std::exception& e) {
      Error(Where(at), std::string("bad target: the world cannot be generated: ") + e.what());
      return;
    }
    if (std::optional<TargetProblem> problem = ResolveTarget(structures, *s.planned->target)) {
      Error(Where(problem->key), problem->message);
    }
  }

  static std::string Number(double x) {
    std::ostringstream out;
    out << x;
    return out.str();
  }

  // runs one Validate() until it passes, reporting each error at its key and resetting that key
  // to its default so the next error (if any) shows: every problem in one pass
  template <typename Fn>
  void Check(const std::string& prefix, Fn validate) {
    const Schema& schema = Schema::Get();
    std::set<std::string> seen;
    for (int round = 0; round < 64; ++round) {
      const std::string error = validate();
      if (error.empty() || !seen.insert(error).second) return;
      const size_t eq = error.find(" = ");
      const size_t colon = error.find(": ");
      const size_t end = std::min(eq, colon);
      const std::string field = prefix + "." + error.substr(0, end);
      const std::string rest = end == std::string::npos ? "" : error.substr(end);
      const Leaf* leaf = schema.FindByOptionsPath(field);
      if (!leaf) {
        Error(root_location_, "out of range: " + error);
        return;
      }
      const std::string suffix = field.substr(leaf->options_path.size());
      Error(Where(leaf->path, suffix), "out of range: " + leaf->path + suffix + rest);
      leaf->reset(draft_, base_);
    }
  }

  void ValidateAll() {
    Scenario& s = draft_.scenario;
    if (s.world.kind != WorldSource::Kind::kMjcf) {
      Check("scenario.world.spec", [&] { return s.world.spec.Validate(); });
    }
    if (s.world.kind == WorldSource::Kind::kMesh) {
      Check("scenario.world.mesh_load", [&] { return s.world.mesh_load.Validate(); });
      Check("scenario.world.mesh_placement", [&] { return s.world.mesh_placement.Validate(); });
    }
    if (s.world.kind == WorldSource::Kind::kMjcf) {
      const Eigen::AlignedBox2d& area = s.world.mjcf_area;
      if (!((area.max() - area.min()).array() > 0.0).all()) {
        Error(Where("world.mjcf.area_max"),
              "out of range: world.mjcf.area_max must exceed area_min in x and y");
      }
    }
    Check("scenario.sim", [&] { return s.sim.Validate(); });
    Check("scenario.depth", [&] { return s.depth.Validate(); });
    Check("scenario.onboard", [&] { return s.onboard.Validate(); });
    Check("scenario.success", [&] { return s.success.Validate(); });
    Check("scenario.outputs", [&] { return s.outputs.Validate(); });
    Check("scenario.randomize", [&] { return s.randomize.Validate(); });
    if (!IsNonNegativeFinite(s.debug.at_s)) {
      Error(Where("debug.at"),
            "out of range: debug.at = " + Number(s.debug.at_s) + ": must be >= 0");
    }
    CheckGeometry();
  }

  static bool IsNonNegativeFinite(double x) { return std::isfinite(x) && x >= 0.0; }

  // the survey and the start must lie in the world, the start (with its jitter) on the pad
  void CheckGeometry() {
    const Scenario& s = draft_.scenario;
    if (s.world.kind == WorldSource::Kind::kMjcf) return;
    const Eigen::Vector2d half(s.world.spec.size_x / 2, s.world.spec.size_y / 2);
    const mission::MissionOptions& m = s.onboard.mission;
    for (const auto& [leaf, corner] : {std::pair{"mission.survey.min", m.survey_min_W},
                                       {"mission.survey.max", m.survey_max_W}}) {
      if ((corner.array().abs() > half.array()).any()) {
        Error(Where(leaf), std::string("out of range: ") + leaf + " = [" + Number(corner.x()) +
                               ", " + Number(corner.y()) + "]: outside the world (x in ±" +
                               Number(half.x()) + ", y in ±" + Number(half.y()) + " m)");
      }
    }
    const double reach = s.sim.start.p_W.head<2>().norm() +
                         std::sqrt(2.0) * s.randomize.start_position +
                         std::sqrt(2.0) * s.sim.vehicle.gear_half_span;
    if (reach > s.world.spec.launch_pad_radius + 1e-9) {
      const bool jitter = s.randomize.start_position > 0.0;
      Error(Where(jitter ? "randomize.start_position" : "vehicle.start.position"),
            std::string("out of range: ") +
                (jitter ? "randomize.start_position" : "vehicle.start.position") +
                ": the feet can start off the launch pad (radius world.launch_pad_radius = " +
                Number(s.world.spec.launch_pad_radius) + " m)");
    }
  }

  void ValidateRandomized(uint64_t seed) {
    const Scenario& s = draft_.scenario;
    const std::pair<const char*, std::string> parts[] = {{"sim", s.sim.Validate()},
                                                         {"world", s.world.spec.Validate()}};
    for (const auto& [name, error] : parts) {
      if (!error.empty()) {
        Error(Where("randomize.world_seed"), "out of range: randomize with seed " +
                                                 std::to_string(seed) + " gives " + name + "." +
                                                 error);
      }
    }
  }

  std::string file_;
  std::vector<Diagnostic>* diagnostics_;
  std::set<std::string> rejected_;  // leaf paths whose value did not parse
  Draft draft_;
  Draft base_;
  Location root_location_;
  std::map<std::string, const Value*> located_;
  std::map<std::string, const Value*> section_located_;
};

}  // namespace

LoadResult LoadScenarioText(const std::string& text, const std::string& file,
                            const std::vector<std::string>& set_overrides,
                            std::optional<uint64_t> seed) {
  LoadResult result;
  std::optional<Value> root = ParseYaml(text, file, 0, 0, &result.diagnostics);
  if (!root) return result;
  try {
    Loader loader(file, &result.diagnostics);
    std::optional<Scenario> scenario = loader.Load(*root, set_overrides, seed);
    if (result.diagnostics.empty()) result.scenario = std::move(scenario);
    // in file order (the walk, the derived values and the validation each find their own);
    // --set arguments after the file
    std::stable_sort(result.diagnostics.begin(), result.diagnostics.end(),
                     [&](const Diagnostic& a, const Diagnostic& b) {
                       return std::make_tuple(a.file != file, a.file, a.line, a.column) <
                              std::make_tuple(b.file != file, b.file, b.line, b.column);
                     });
  } catch (const std::exception& e) {
    // a bug of ours, never a crash: report it where the file begins
    result.diagnostics.push_back({file, 1, 1, std::string("internal error: ") + e.what()});
    result.scenario.reset();
  }
  return result;
}

LoadResult LoadScenario(const std::string& path, const std::vector<std::string>& set_overrides,
                        std::optional<uint64_t> seed) {
  LoadResult result;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    result.diagnostics.push_back({path, 0, 0, "missing file: no such scenario file"});
    return result;
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxFileBytes) {
    result.diagnostics.push_back(
        {path, 0, 0, ec ? "cannot read the file: " + ec.message() : "the file is over 1 MiB"});
    return result;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) {
    result.diagnostics.push_back({path, 0, 0, "cannot read the file"});
    return result;
  }
  return LoadScenarioText(text.str(), path, set_overrides, seed);
}

}  // namespace lander::scenario
