#include "app/montecarlo/batch_plan.h"

#include <cctype>

namespace lander::montecarlo {

nlohmann::json Manifest::ToJson() const {
  nlohmann::json variant_list = nlohmann::json::array();
  for (const Variant& v : variants) {
    nlohmann::json j = {{"name", v.name}, {"sets", v.sets}};
    if (v.value) j["value"] = *v.value;
    variant_list.push_back(j);
  }
  return {{"scenario", scenario},
          {"seed0", seed0},
          {"runs", runs},
          {"sets", sets},
          {"axis", {{"kind", axis_kind}, {"path", axis_path}}},
          {"variants", variant_list},
          {"shard", {{"index", shard.index}, {"count", shard.count}}}};
}

std::optional<Manifest> Manifest::FromJson(const nlohmann::json& j, std::string* error) {
  try {
    Manifest m;
    m.scenario = j.at("scenario").get<std::string>();
    m.seed0 = j.at("seed0").get<uint64_t>();
    m.runs = j.at("runs").get<int>();
    m.sets = j.at("sets").get<std::vector<std::string>>();
    m.axis_kind = j.at("axis").at("kind").get<std::string>();
    m.axis_path = j.at("axis").at("path").get<std::string>();
    for (const nlohmann::json& v : j.at("variants")) {
      Variant variant;
      variant.name = v.at("name").get<std::string>();
      variant.sets = v.at("sets").get<std::vector<std::string>>();
      if (v.contains("value")) variant.value = v.at("value").get<double>();
      m.variants.push_back(variant);
    }
    m.shard.index = j.at("shard").at("index").get<int>();
    m.shard.count = j.at("shard").at("count").get<int>();
    if (m.variants.empty() || m.runs < 1) throw std::invalid_argument("no variants or runs");
    return m;
  } catch (const std::exception& e) {
    *error = e.what();
    return std::nullopt;
  }
}

bool Manifest::SameBatch(const Manifest& other) const {
  return scenario == other.scenario && seed0 == other.seed0 && sets == other.sets &&
         axis_kind == other.axis_kind && axis_path == other.axis_path &&
         ToJson()["variants"] == other.ToJson()["variants"];
}

int Manifest::VariantIndex(const std::string& name) const {
  for (size_t i = 0; i < variants.size(); ++i) {
    if (variants[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Manifest MakeManifest(const BatchOptions& options) {
  Manifest m;
  m.scenario = options.scenario;
  m.seed0 = options.seed0;
  m.runs = options.runs;
  m.sets = options.sets;
  m.shard = options.shard;
  const std::optional<VariantAxis>& axis = options.compare ? options.compare : options.sweep;
  if (!axis) {
    m.variants.push_back({"default", options.sets, std::nullopt});
    return m;
  }
  m.axis_kind = options.compare ? "compare" : "sweep";
  m.axis_path = axis->path;
  for (const std::string& value : axis->values) {
    Variant v;
    v.name = axis->path + "=" + value;
    v.sets = options.sets;
    v.sets.push_back(v.name);  // after the batch's own, so the axis value wins
    double number = 0.0;
    if (options.sweep && ParseNumber(value, &number)) v.value = number;
    m.variants.push_back(v);
  }
  return m;
}

bool InShard(uint64_t seed, uint64_t seed0, const Shard& shard) {
  return (seed - seed0) % static_cast<uint64_t>(shard.count) ==
         static_cast<uint64_t>(shard.index - 1);
}

std::vector<EpisodeKey> PlanEpisodes(const Manifest& manifest) {
  std::vector<EpisodeKey> keys;
  for (int i = 0; i < manifest.runs; ++i) {
    const uint64_t seed = manifest.seed0 + static_cast<uint64_t>(i);
    if (!InShard(seed, manifest.seed0, manifest.shard)) continue;
    for (size_t v = 0; v < manifest.variants.size(); ++v) {
      keys.push_back({static_cast<int>(v), seed});
    }
  }
  return keys;
}

std::filesystem::path EpisodeDirectory(const std::filesystem::path& out, const Manifest& manifest,
                                       const EpisodeKey& key) {
  // a file-name-safe form of the variant name; the index keeps distinct names distinct
  std::string name = manifest.variants.at(key.variant).name;
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '=')
      ch = '_';
  }
  return out / "episodes" / ("v" + std::to_string(key.variant) + "_" + name) /
         ("seed_" + std::to_string(key.seed));
}

}  // namespace lander::montecarlo
