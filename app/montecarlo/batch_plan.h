#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/montecarlo/batch_options.h"

namespace lander::montecarlo {

// one configuration every seed runs with: the batch's own overrides plus its axis value
struct Variant {
  std::string name;               // "default", or "path=value" for a compare/sweep variant
  std::vector<std::string> sets;  // path=value overrides passed to the episode
  std::optional<double> value;    // the sweep value
};

// what identifies a batch: the same manifest means the same episodes, whatever the shard.
// stored as DIR/batch.json; --resume and merge check it
struct Manifest {
  std::string scenario;
  uint64_t seed0 = 0;
  int runs = 0;                   // seeds per variant
  std::vector<std::string> sets;  // overrides of every variant
  std::string axis_kind;          // "", "compare" or "sweep"
  std::string axis_path;
  std::vector<Variant> variants;  // at least one
  Shard shard;                    // which seeds this directory holds (1/1 after a merge)

  nlohmann::json ToJson() const;
  static std::optional<Manifest> FromJson(const nlohmann::json& j, std::string* error);
  // the fields that must agree for two directories to hold parts of one batch (not runs, shard)
  bool SameBatch(const Manifest& other) const;
  int VariantIndex(const std::string& name) const;  // -1 when unknown
};

Manifest MakeManifest(const BatchOptions& options);

// one episode to run
struct EpisodeKey {
  int variant = 0;  // index into Manifest::variants
  uint64_t seed = 0;
  auto operator<=>(const EpisodeKey&) const = default;
};

// the shard's episodes in run order: seed by seed, every variant of a seed together (so the pairs
// of a comparison complete together when a batch is cut short)
std::vector<EpisodeKey> PlanEpisodes(const Manifest& manifest);

// true when seed belongs to the shard
bool InShard(uint64_t seed, uint64_t seed0, const Shard& shard);

// folder of one episode's artifacts below the batch directory
std::filesystem::path EpisodeDirectory(const std::filesystem::path& out, const Manifest& manifest,
                                       const EpisodeKey& key);

}  // namespace lander::montecarlo
