#include "app/montecarlo/shard_status.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "app/montecarlo/batch.h"
#include "app/montecarlo/episode_record.h"
#include "app/montecarlo/results_log.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;

std::optional<Manifest> ReadBatchJson(const fs::path& dir, std::string* error) {
  std::ifstream in(dir / "batch.json");
  if (!in) {
    *error = (dir / "batch.json").string() + ": cannot read";
    return std::nullopt;
  }
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  std::string why = "not JSON";
  std::optional<Manifest> m = j.is_discarded() ? std::nullopt : Manifest::FromJson(j, &why);
  if (!m) *error = (dir / "batch.json").string() + ": not a batch manifest: " + why;
  return m;
}

Manifest WithShard(Manifest m, Shard shard) {
  m.shard = shard;
  return m;
}

// the shard's counts from its directory; expected is what the batch says it should hold
ShardProgress ReadShard(const fs::path& dir, const Manifest& expected) {
  ShardProgress p;
  p.shard = expected.shard;
  p.dir = dir;
  p.planned = static_cast<int>(PlanEpisodes(expected).size());
  std::error_code ec;
  if (dir.empty() || !fs::is_directory(dir, ec)) return p;
  p.state = ShardState::kStarted;
  // a task writes batch.json before its first episode: without it nothing has run yet
  if (!fs::exists(dir / "batch.json", ec)) return p;
  const std::optional<Manifest> m = ReadBatchJson(dir, &p.problem);
  if (m && (!m->SameBatch(expected) || m->runs != expected.runs ||
            m->shard.index != expected.shard.index || m->shard.count != expected.shard.count)) {
    p.problem = dir.string() + " holds another batch or shard";
  }
  const LoadedResults loaded = LoadResults(dir / "results.jsonl");
  if (p.problem.empty() && !loaded.error.empty()) p.problem = loaded.error;
  if (!p.problem.empty()) {
    p.state = ShardState::kUnreadable;
    return p;
  }
  for (const nlohmann::json& r : SortedRecords(expected, loaded.records)) {
    ++p.recorded;
    p.successes += Succeeded(r);
    p.errors += IsError(r);
  }
  p.state = p.recorded == 0          ? ShardState::kStarted
            : p.recorded < p.planned ? ShardState::kPartial
                                     : ShardState::kComplete;
  return p;
}

// episodes of the batch in a merged directory; -1 when it has no results yet
int CountMerged(const fs::path& dir, const Manifest& batch) {
  if (!fs::exists(dir / "results.jsonl")) return -1;
  const LoadedResults loaded = LoadResults(dir / "results.jsonl");
  return static_cast<int>(SortedRecords(batch, loaded.records).size());
}

std::optional<BatchProgress> FromSubmitDirectory(const fs::path& dir, std::string* error) {
  const SubmitLayout layout{dir};
  std::optional<SubmitRecord> record = ReadSubmitRecord(layout, error);
  if (!record) return std::nullopt;
  BatchProgress progress;
  progress.dir = dir;
  progress.batch = WithShard(record->batch, Shard{});
  for (int k = 1; k <= record->shards; ++k)
    progress.shards.push_back(
        ReadShard(layout.Shard(k), WithShard(record->batch, Shard{k, record->shards})));
  progress.merged_dir = layout.Merged();
  progress.merged = CountMerged(progress.merged_dir, progress.batch);
  progress.record = std::move(record);
  return progress;
}

// batch directories side by side (the shards of one batch, and perhaps its merge)
std::optional<BatchProgress> FromShardDirectories(const fs::path& dir, std::string* error) {
  std::vector<std::pair<fs::path, Manifest>> found;
  std::error_code ec;
  if (fs::exists(dir / "batch.json", ec)) {
    const std::optional<Manifest> m = ReadBatchJson(dir, error);
    if (!m) return std::nullopt;
    found.emplace_back(dir, *m);
  } else {
    std::vector<fs::path> subdirs;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
      if (e.is_directory() && fs::exists(e.path() / "batch.json")) subdirs.push_back(e.path());
    }
    std::sort(subdirs.begin(), subdirs.end());
    for (const fs::path& sub : subdirs) {
      const std::optional<Manifest> m = ReadBatchJson(sub, error);
      if (!m) return std::nullopt;
      found.emplace_back(sub, *m);
    }
  }
  if (found.empty()) {
    *error = dir.string() +
             ": not a batch directory (no submit.json, no batch.json in it or its subdirectories)";
    return std::nullopt;
  }
  // the shard count of the batch: the largest found; a 1/1 directory beside shards is their merge
  int count = 1;
  for (const auto& [path, m] : found) count = std::max(count, m.shard.count);
  BatchProgress progress;
  progress.dir = dir;
  progress.batch = WithShard(found.front().second, Shard{});
  std::map<int, fs::path> shard_dirs;
  for (const auto& [path, m] : found) {
    if (!m.SameBatch(progress.batch)) {
      *error = path.string() + " and " + found.front().first.string() + " hold different batches";
      return std::nullopt;
    }
    progress.batch.runs = std::max(progress.batch.runs, m.runs);
    if (m.shard.count == count && (count > 1 || found.size() == 1)) {
      if (!shard_dirs.emplace(m.shard.index, path).second) {
        *error = "two directories hold shard " + std::to_string(m.shard.index) + "/" +
                 std::to_string(count) + ": " + shard_dirs[m.shard.index].string() + " and " +
                 path.string();
        return std::nullopt;
      }
    } else if (m.shard.count == 1) {
      progress.merged_dir = path;
    } else {
      *error = path.string() + " is shard " + std::to_string(m.shard.index) + "/" +
               std::to_string(m.shard.count) + " beside shards of " + std::to_string(count);
      return std::nullopt;
    }
  }
  for (int k = 1; k <= count; ++k) {
    const auto it = shard_dirs.find(k);
    progress.shards.push_back(ReadShard(it == shard_dirs.end() ? fs::path() : it->second,
                                        WithShard(progress.batch, Shard{k, count})));
  }
  if (!progress.merged_dir.empty())
    progress.merged = CountMerged(progress.merged_dir, progress.batch);
  return progress;
}

std::string Pad(const std::string& text, size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

}  // namespace

const char* ToString(ShardState state) {
  switch (state) {
    case ShardState::kWaiting:
      return "waiting";
    case ShardState::kStarted:
      return "started";
    case ShardState::kPartial:
      return "partial";
    case ShardState::kComplete:
      return "complete";
    case ShardState::kUnreadable:
      return "unreadable";
  }
  return "unknown";
}

int BatchProgress::Planned() const { return static_cast<int>(PlanEpisodes(batch).size()); }

int BatchProgress::Recorded() const {
  int n = 0;
  for (const ShardProgress& s : shards) n += s.recorded;
  return n;
}

bool BatchProgress::ShardsComplete() const {
  return std::all_of(shards.begin(), shards.end(),
                     [](const ShardProgress& s) { return s.state == ShardState::kComplete; });
}

std::optional<BatchProgress> ReadProgress(const fs::path& dir, std::string* error) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *error = dir.string() + ": no such directory";
    return std::nullopt;
  }
  const fs::path absolute = fs::absolute(dir).lexically_normal();
  if (fs::exists(SubmitLayout{absolute}.Record(), ec)) return FromSubmitDirectory(absolute, error);
  return FromShardDirectories(absolute, error);
}

std::vector<int> UnfinishedShards(const BatchProgress& progress) {
  std::vector<int> list;
  for (const ShardProgress& s : progress.shards) {
    if (s.state != ShardState::kComplete) list.push_back(s.shard.index);
  }
  return list;
}

std::string ProgressText(const BatchProgress& p) {
  std::ostringstream out;
  const uint64_t last_seed = p.batch.seed0 + static_cast<uint64_t>(p.batch.runs) - 1;
  out << p.dir.string() << ": " << p.batch.scenario << ", seeds " << p.batch.seed0 << ".."
      << last_seed << ", " << p.batch.variants.size()
      << (p.batch.variants.size() == 1 ? " variant, " : " variants, ") << p.shards.size()
      << (p.shards.size() == 1 ? " shard\n" : " shards\n");
  out << "shard   episodes   successes  errors  state\n";
  int successes = 0, errors = 0;
  for (const ShardProgress& s : p.shards) {
    const bool counted = s.state != ShardState::kWaiting && s.state != ShardState::kUnreadable;
    out << Pad(std::to_string(s.shard.index) + "/" + std::to_string(s.shard.count), 8)
        << Pad((counted ? std::to_string(s.recorded) : "-") + "/" + std::to_string(s.planned), 11)
        << Pad(counted ? std::to_string(s.successes) : "-", 11)
        << Pad(counted ? std::to_string(s.errors) : "-", 8) << ToString(s.state);
    if (s.state == ShardState::kUnreadable) out << ": " << s.problem;
    if (s.state != ShardState::kWaiting) out << "  " << s.dir.string();
    out << "\n";
    successes += s.successes;
    errors += s.errors;
  }
  out << Pad("all", 8) << Pad(std::to_string(p.Recorded()) + "/" + std::to_string(p.Planned()), 11)
      << Pad(std::to_string(successes), 11) << Pad(std::to_string(errors), 8)
      << (p.ShardsComplete() ? "complete" : "incomplete") << "\n";
  if (!p.merged_dir.empty()) {
    out << "merged: ";
    if (p.merged < 0) {
      out << "not yet";
    } else {
      out << p.merged << "/" << p.Planned() << " episodes";
    }
    out << " in " << p.merged_dir.string() << "\n";
  }
  if (p.record && !p.record->submissions.empty()) {
    const Submission& s = p.record->submissions.back();
    out << "last submission (" << p.record->submissions.size() << " in all): ";
    if (!s.array_job.empty())
      out << "array job " << s.array_job << " (tasks " << ArrayList(s.shards) << "), ";
    out << "merge job " << s.merge_job << "; read from the directories, not from Slurm\n";
  }
  return out.str();
}

}  // namespace lander::montecarlo
