#include "app/scenario/as_run.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "app/scenario/convert.h"
#include "app/scenario/set_override.h"
#include "app/scenario/yaml_tree.h"
#include "core/number_text.h"

namespace lander::scenario {
namespace {

// the randomize: draws go in as overrides numbered from here, so their comments tell them apart
constexpr int kDrawIndex = 100000;

// exact text: the reloaded value is the drawn one to the last bit. appended piece by piece:
// gcc 12 warns falsely (-Wrestrict) on "literal" + std::string at -O3
std::string Exact(double x) { return NumberText(x); }
std::string Pair(double a, double b) {
  std::string text("[");
  AppendNumber(text, a);
  text.append(", ");
  AppendNumber(text, b);
  text.append("]");
  return text;
}
std::string Exact(const Eigen::Vector3d& v) {
  std::string text = Pair(v.x(), v.y());
  text.pop_back();
  text.append(", ");
  AppendNumber(text, v.z());
  text.append("]");
  return text;
}
std::string Exact(const std::vector<TimeWindow>& windows) {
  std::string text("[");
  for (size_t i = 0; i < windows.size(); ++i) {
    if (i > 0) text.append(", ");
    text.append(Pair(windows[i].start, windows[i].end));
  }
  text.append("]");
  return text;
}

bool AllScalars(const Value& v) {
  for (const Value& item : v.items) {
    if (item.kind != Value::Kind::kScalar) return false;
  }
  return true;
}

// the comment that says where a value came from; "" for the file's own
std::string Origin(const Value& v, uint64_t seed) {
  const std::string& file = v.location.file;
  if (file.rfind("--set #", 0) != 0) return "";
  const int index = std::stoi(file.substr(7)) - 1;
  return index >= kDrawIndex ? "randomize: drawn from seed " + std::to_string(seed)
                             : file.substr(0, 5);  // "--set"
}

void Emit(YAML::Emitter& out, const Value& v, uint64_t seed) {
  switch (v.kind) {
    case Value::Kind::kNull:
      out << YAML::Null;
      break;
    case Value::Kind::kScalar:
      out << v.scalar;
      break;
    case Value::Kind::kSequence:
      if (AllScalars(v) || v.items.empty()) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const Value& item : v.items) Emit(out, item, seed);
      out << YAML::EndSeq;
      break;
    case Value::Kind::kMapping:
      out << YAML::BeginMap;
      for (const Entry& e : v.entries) {
        out << YAML::Key << e.key << YAML::Value;
        Emit(out, e.value, seed);
        if (e.value.kind != Value::Kind::kMapping) {
          if (const std::string origin = Origin(e.value, seed); !origin.empty())
            out << YAML::Comment(origin);
        }
      }
      out << YAML::EndMap;
      break;
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> RandomizedKeys(const Scenario& s) {
  const Randomize& r = s.randomize;
  std::vector<std::pair<std::string, std::string>> keys;
  // the sensors' streams follow the episode seed only with sensor_noise
  if (r.sensor_noise) keys.emplace_back("seed", Show(s.seed));
  if (r.world_seed) keys.emplace_back("world.seed", Show(s.world.spec.seed));
  if (r.start_position > 0.0) keys.emplace_back("vehicle.start.position", Exact(s.sim.start.p_W));
  if (r.start_yaw_deg > 0.0) keys.emplace_back("vehicle.start.yaw", Exact(s.sim.start.yaw));
  if (r.mag_heading_error_deg > 0.0) {
    keys.emplace_back("sensors.mag.heading_error_deg", Exact(s.sim.mag.heading_error_deg));
  }
  if (r.wind_speed.enabled || r.wind_direction_deg.enabled) {
    const Eigen::Vector3d& wind = s.sim.wind.steady_W;
    keys.emplace_back("wind.speed", Exact(wind.head<2>().norm()));
    keys.emplace_back("wind.direction_deg",
                      Exact(std::atan2(wind.y(), wind.x()) * 180.0 / std::numbers::pi));
  }
  if (r.initial_charge.enabled) {
    keys.emplace_back("sensors.battery.initial_charge",
                      Exact(s.sim.battery.initial_state_of_charge));
  }
  if (r.fault_time > 0.0) {
    keys.emplace_back("faults.gps_dropouts", Exact(s.sim.gps.dropouts));
    keys.emplace_back("faults.comms_losses", Exact(s.sim.link.losses));
    keys.emplace_back("faults.mag_dropouts", Exact(s.sim.mag.dropouts));
  }
  if (r.trigger_time > 0.0 && s.planned) {
    keys.emplace_back("mission.trigger.time", Exact(s.planned->time_s));
  }
  return keys;
}

std::string ScenarioAsRunYaml(const std::string& path, const std::vector<std::string>& sets,
                              const Scenario& ran, bool seeded) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) return "";
  std::vector<Diagnostic> problems;
  std::optional<Value> root = ParseYaml(text.str(), path, 0, 0, &problems);
  if (!root || root->kind != Value::Kind::kMapping) return "";
  // the loader's own steps, so the text means what the run meant
  ExpandShorthands(*root, "");
  for (size_t i = 0; i < sets.size(); ++i)
    ApplySetOverride(*root, sets[i], static_cast<int>(i), &problems);
  if (seeded) {
    int index = kDrawIndex;
    for (const auto& [key, value] : RandomizedKeys(ran))
      ApplySetOverride(*root, key + "=" + value, index++, &problems);
  }
  if (!problems.empty()) return "";

  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::Comment("the scenario as run: " + path +
                       (sets.empty() ? "" : " with its --set overrides") +
                       (seeded ? ", randomize: drawn from seed " + std::to_string(ran.seed) : ""));
  out << YAML::Newline;
  out << YAML::Comment("`lander run` of this text without --seed flies with the same options");
  out << YAML::Newline;
  Emit(out, *root, ran.seed);
  return std::string(out.c_str()) + "\n";
}

}  // namespace lander::scenario
