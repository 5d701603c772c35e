#include "app/montecarlo/episode_record.h"

#include <limits>

namespace lander::montecarlo {
namespace {

const nlohmann::json* Find(const nlohmann::json& record, const std::string& path) {
  const nlohmann::json* node = &record;
  size_t begin = 0;
  while (true) {
    const size_t dot = path.find('.', begin);
    const std::string key = path.substr(begin, dot - begin);
    if (!node->is_object()) return nullptr;
    const auto it = node->find(key);
    if (it == node->end()) return nullptr;
    node = &*it;
    if (dot == std::string::npos) return node;
    begin = dot + 1;
  }
}

}  // namespace

nlohmann::json MakeRecord(const Manifest& manifest, const EpisodeKey& key,
                          const EpisodeOutcome& outcome) {
  nlohmann::json record;
  if (outcome.status == EpisodeStatus::kCompleted) {
    record = outcome.result;
    // an episode that ran to the end may still be void (its physics broke): it says so itself
    if (!record.contains("status")) record["status"] = "ok";
  } else {
    record["scenario"] = manifest.scenario;
    record["status"] = "error";
    record["error"] = outcome.message;
    record["success"] = false;
    record["failure_reason"] = "error";
  }
  record["seed"] = key.seed;
  record["variant"] = manifest.variants.at(key.variant).name;
  if (!record["timing"].is_object()) record["timing"] = nlohmann::json::object();
  record["timing"]["episode_wall_s"] = outcome.wall_s;
  return record;
}

std::optional<EpisodeKey> RecordKey(const Manifest& manifest, const nlohmann::json& record) {
  const auto seed = record.find("seed");
  const auto variant = record.find("variant");
  if (seed == record.end() || !seed->is_number_unsigned() || variant == record.end() ||
      !variant->is_string())
    return std::nullopt;
  const int index = manifest.VariantIndex(variant->get<std::string>());
  if (index < 0) return std::nullopt;
  return EpisodeKey{index, seed->get<uint64_t>()};
}

nlohmann::json WithoutTiming(nlohmann::json record) {
  record.erase("timing");
  return record;
}

double NumberAt(const nlohmann::json& record, const std::string& path) {
  const nlohmann::json* node = Find(record, path);
  if (node == nullptr || !node->is_number()) return std::numeric_limits<double>::quiet_NaN();
  return node->get<double>();
}

std::string StringAt(const nlohmann::json& record, const std::string& path,
                     const std::string& fallback) {
  const nlohmann::json* node = Find(record, path);
  return node != nullptr && node->is_string() ? node->get<std::string>() : fallback;
}

bool Succeeded(const nlohmann::json& record) {
  const auto it = record.find("success");
  return it != record.end() && it->is_boolean() && it->get<bool>();
}

bool IsError(const nlohmann::json& record) { return StringAt(record, "status", "") == "error"; }

}  // namespace lander::montecarlo
