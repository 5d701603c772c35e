#include "app/montecarlo/batch.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "app/montecarlo/checks.h"
#include "app/montecarlo/episode_pool.h"
#include "app/montecarlo/episode_record.h"
#include "app/montecarlo/progress.h"
#include "app/montecarlo/report_html.h"
#include "app/montecarlo/results_log.h"
#include "app/montecarlo/summary.h"

namespace lander::montecarlo {
namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_stop_signal = 0;
void OnStopSignal(int sig) { g_stop_signal = sig; }

// SIGINT/SIGTERM set a flag for the loop while installed; the previous handlers come back after
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// an episode ended by SIGTERM, SIGINT or SIGHUP was most likely stopped together with the batch:
// a scheduler cancelling a job signals every process in it, the episodes first perhaps. waits a
// moment for the batch's own signal; when it comes, the episode is no result (--resume reruns it)
bool StoppedWithTheBatch(const EpisodeOutcome& outcome) {
  if (outcome.signal != SIGTERM && outcome.signal != SIGINT && outcome.signal != SIGHUP)
    return false;
  for (int i = 0; i < 50 && g_stop_signal == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return g_stop_signal != 0;
}

int BadInput(const std::string& message) {
  std::fprintf(stderr, "lander mc: %s\n", message.c_str());
  return 2;
}

bool InBatch(const Manifest& manifest, const EpisodeKey& key) {
  return key.seed >= manifest.seed0 &&
         key.seed - manifest.seed0 < static_cast<uint64_t>(manifest.runs) &&
         InShard(key.seed, manifest.seed0, manifest.shard);
}

// the failed episodes whose folder kept the page `lander run` wrote, in record order
std::vector<EpisodePage> FailedEpisodePages(const Manifest& manifest,
                                            const std::vector<nlohmann::json>& records,
                                            const fs::path& out) {
  std::vector<EpisodePage> pages;
  for (const nlohmann::json& r : records) {
    const std::optional<EpisodeKey> key = RecordKey(manifest, r);
    if (!key || Succeeded(r)) continue;
    const fs::path page = EpisodeDirectory(out, manifest, *key) / "report.html";
    if (!fs::is_regular_file(page)) continue;
    pages.push_back({manifest.variants[key->variant].name, key->seed,
                     StringAt(r, "failure_reason", "failed"),
                     fs::relative(page, out).generic_string()});
  }
  return pages;
}

// summary.json, summary.md, plots and report.html from the sorted records, then the checks;
// returns the exit status of the checks
int WriteOutputs(const Manifest& manifest, const std::vector<nlohmann::json>& records,
                 const std::optional<SessionTiming>& session, const BackdropProvider& provider,
                 const fs::path& out, const Checks& checks) {
  nlohmann::json summary = Summarize(manifest, records, session);
  checks.AddTo(manifest, records, &summary);
  WriteFileAtomically(out / "summary.json", summary.dump(2) + "\n");
  WriteFileAtomically(out / "summary.md", SummaryMarkdown(summary));
  std::optional<SafetyBackdrop> backdrop;
  if (provider) {
    try {
      backdrop = provider(manifest);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "lander mc: no touchdown map: %s\n", e.what());
    }
  }
  const std::vector<PlotFile> plots = WritePlots(manifest, records, summary, backdrop, out);
  WriteFileAtomically(out / "report.html",
                      ReportHtml(summary, plots, out, FailedEpisodePages(manifest, records, out)));

  for (const nlohmann::json& v : summary["variants"]) {
    const nlohmann::json& s = v["success"];
    std::printf("lander mc: %s: success %d/%d = %s%% (Wilson 95%% %s-%s%%), errors %d\n",
                v["name"].get<std::string>().c_str(), s["successes"].get<int>(),
                s["episodes"].get<int>(), FormatNumber(100.0 * NumberAt(s, "rate"), 1).c_str(),
                FormatNumber(100.0 * s["wilson95"][0].get<double>(), 1).c_str(),
                FormatNumber(100.0 * s["wilson95"][1].get<double>(), 1).c_str(),
                v["errors"].get<int>());
  }
  if (summary.contains("compare")) {
    for (const nlohmann::json& p : summary["compare"]["pairs"])
      std::printf("lander mc: %s vs %s: %d pairs, discordant %d/%d, McNemar exact p = %s\n",
                  p["first"].get<std::string>().c_str(), p["second"].get<std::string>().c_str(),
                  p["pairs"].get<int>(), p["first_only"].get<int>(), p["second_only"].get<int>(),
                  FormatNumber(p["mcnemar_exact_p"], 4).c_str());
  }
  std::printf("lander mc: wrote %s (results.jsonl, summary.json, summary.md, report.html)\n",
              out.c_str());
  return checks.Finish(manifest, records, summary, out, "lander mc");
}

}  // namespace

std::optional<Manifest> ReadManifest(const fs::path& path, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path.string() + ": cannot read (not a lander mc batch directory?)";
    return std::nullopt;
  }
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  std::string why;
  std::optional<Manifest> m = j.is_discarded() ? std::nullopt : Manifest::FromJson(j, &why);
  if (!m) *error = path.string() + ": not a batch manifest" + (why.empty() ? "" : ": " + why);
  return m;
}

std::vector<nlohmann::json> SortedRecords(const Manifest& manifest,
                                          const std::vector<nlohmann::json>& records) {
  std::map<EpisodeKey, const nlohmann::json*> sorted;
  for (const nlohmann::json& r : records) {
    const std::optional<EpisodeKey> key = RecordKey(manifest, r);
    if (key && InBatch(manifest, *key)) sorted.emplace(*key, &r);
  }
  std::vector<nlohmann::json> list;
  for (const auto& [key, r] : sorted) list.push_back(*r);
  return list;
}

int RunBatch(const BatchOptions& options, const BackdropProvider& backdrop) {
  if (const std::string error = options.Validate(); !error.empty()) return BadInput(error);
  if (options.out.empty()) return BadInput("--out: must name an output directory");
  if (!fs::is_regular_file(options.scenario))
    return BadInput("scenario " + options.scenario + ": no such file");
  const fs::path out(options.out);
  const fs::path results_path = out / "results.jsonl", manifest_path = out / "batch.json";
  const Manifest manifest = MakeManifest(options);

  if (!options.resume && (fs::exists(results_path) || fs::exists(manifest_path)))
    return BadInput(out.string() +
                    " already holds a batch: pass --resume to continue it, or choose another "
                    "--out");
  if (options.resume && fs::exists(manifest_path)) {
    std::string error;
    const std::optional<Manifest> before = ReadManifest(manifest_path, &error);
    if (!before) return BadInput(error);
    if (!before->SameBatch(manifest) || before->shard.index != manifest.shard.index ||
        before->shard.count != manifest.shard.count)
      return BadInput("--resume: " + manifest_path.string() +
                      " describes another batch (scenario, seed0, --set, --compare/--sweep or "
                      "--shard differ)");
  }
  // a bad gate or baseline stops the batch before it runs anything
  std::string checks_error;
  const std::optional<Checks> checks =
      Checks::Prepare(options.checks, manifest, out, &checks_error);
  if (!checks) return BadInput(checks_error);

  LoadedResults loaded = LoadResults(results_path);
  if (!loaded.error.empty()) return BadInput(loaded.error);
  fs::create_directories(out);
  WriteFileAtomically(manifest_path, manifest.ToJson().dump(2) + "\n");
  if (loaded.truncated_tail) {
    // drop the line a kill cut short, so appends start on a fresh line
    std::fprintf(stderr, "lander mc: %s: dropped an incomplete last line\n", results_path.c_str());
    WriteFileAtomically(results_path, ResultsText(loaded.records));
  }

  std::vector<nlohmann::json> records = SortedRecords(manifest, loaded.records);
  std::set<EpisodeKey> done;
  int successes = 0, errors = 0;
  for (const nlohmann::json& r : records) {
    done.insert(*RecordKey(manifest, r));
    successes += Succeeded(r);
    errors += IsError(r);
  }
  const std::vector<EpisodeKey> plan = PlanEpisodes(manifest);
  std::deque<EpisodeKey> pending;
  for (const EpisodeKey& key : plan) {
    if (!done.count(key)) pending.push_back(key);
  }
  if (options.resume && !done.empty())
    std::fprintf(stderr, "lander mc: resuming: %zu of %zu episodes recorded, %zu to run\n",
                 done.size(), plan.size(), pending.size());

  ResultsAppender appender(results_path);
  Progress progress(static_cast<int>(plan.size()), static_cast<int>(done.size()), successes, errors,
                    options.progress_bar, stderr);
  StopSignals signals;
  EpisodePool pool;
  std::map<int, EpisodeKey> launched;  // launch id -> episode
  int next_id = 0;
  SessionTiming session;
  session.jobs = options.jobs;
  const auto start = std::chrono::steady_clock::now();

  while (!pending.empty() || pool.running() > 0) {
    while (!pending.empty() && pool.running() < options.jobs) {
      const EpisodeKey key = pending.front();
      pending.pop_front();
      EpisodeLaunch launch;
      launch.id = next_id++;
      launch.command = options.episode_command;
      launch.scenario = options.scenario;
      launch.seed = key.seed;
      launch.sets = manifest.variants[key.variant].sets;
      launch.dir = EpisodeDirectory(out, manifest, key);
      launch.timeout_s = options.timeout_s;
      launch.memory_limit_mb = options.memory_limit_mb;
      pool.Start(launch);
      launched[launch.id] = key;
    }
    for (const EpisodeOutcome& outcome : pool.Wait(0.25)) {
      if (StoppedWithTheBatch(outcome)) continue;
      const EpisodeKey key = launched.at(outcome.id);
      const std::string name =
          "seed " + std::to_string(key.seed) + " " + manifest.variants[key.variant].name;
      const fs::path dir = EpisodeDirectory(out, manifest, key);
      if (outcome.status == EpisodeStatus::kBadInput) {
        // the scenario or an override is wrong: the same for every seed, so stop here
        pool.KillAll();
        progress.Close();
        return BadInput(name + ": " + outcome.message + ": " + outcome.last_output + " (log " +
                        (dir / "log.txt").string() + ")");
      }
      const nlohmann::json record = MakeRecord(manifest, key, outcome);
      appender.Append(record);
      records.push_back(record);
      ++session.episodes;
      const double sim_s = NumberAt(record, "timing.sim_s");
      if (std::isfinite(sim_s)) session.sim_s += sim_s;
      const bool success = Succeeded(record);
      progress.Finished(
          success, IsError(record),
          name + ": " +
              (IsError(record) ? "error: " + outcome.message + " (log " +
                                     (dir / "log.txt").string() + ": " + outcome.last_output + ")"
                               : StringAt(record, "failure_reason", success ? "none" : "failed")));
      const bool keep =
          options.keep == KeepEpisodes::kAll || (options.keep == KeepEpisodes::kFailed && !success);
      if (!keep) fs::remove_all(dir);
    }
    if (g_stop_signal != 0) {
      pool.KillAll();
      progress.Close();
      std::fprintf(stderr,
                   "lander mc: interrupted by signal %d; finished episodes are in %s, --resume "
                   "continues the batch\n",
                   static_cast<int>(g_stop_signal), results_path.c_str());
      return 130;
    }
  }
  progress.Close();
  session.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // the finished file in a fixed order, whatever order the episodes completed in
  records = SortedRecords(manifest, records);
  WriteFileAtomically(results_path, ResultsText(records));
  std::error_code ignored;
  if (fs::is_empty(out / "episodes", ignored)) fs::remove(out / "episodes", ignored);
  return WriteOutputs(manifest, records, session, backdrop, out, *checks);
}

int MergeBatches(const std::vector<std::string>& dirs, const std::string& out_text,
                 const BackdropProvider& backdrop, const CheckOptions& check_options) {
  if (dirs.empty()) return BadInput("merge: give at least one batch directory");
  if (out_text.empty()) return BadInput("merge: --out is required");
  if (const std::string error = check_options.Validate(); !error.empty())
    return BadInput("merge: " + error);
  std::optional<Manifest> merged;
  std::map<EpisodeKey, std::pair<nlohmann::json, std::string>> episodes;  // record, its dir
  for (const std::string& dir : dirs) {
    std::string error;
    const std::optional<Manifest> m = ReadManifest(fs::path(dir) / "batch.json", &error);
    if (!m) return BadInput("merge: " + error);
    if (!merged) {
      merged = *m;
    } else if (!merged->SameBatch(*m)) {
      return BadInput("merge: " + dir + " holds another batch than " + dirs.front() +
                      " (scenario, seed0, --set or --compare/--sweep differ)");
    }
    merged->runs = std::max(merged->runs, m->runs);
    const fs::path path = fs::path(dir) / "results.jsonl";
    const LoadedResults loaded = LoadResults(path);
    if (!loaded.error.empty()) return BadInput("merge: " + loaded.error);
    if (!fs::exists(path)) return BadInput("merge: " + path.string() + ": no such file");
    if (loaded.truncated_tail)
      std::fprintf(stderr, "lander mc merge: %s: ignored an incomplete last line\n", path.c_str());
    for (const nlohmann::json& record : loaded.records) {
      const std::optional<EpisodeKey> key = RecordKey(*m, record);
      if (!key) return BadInput("merge: " + path.string() + ": a record of an unknown variant");
      const auto [it, inserted] = episodes.emplace(*key, std::make_pair(record, dir));
      if (!inserted && WithoutTiming(it->second.first) != WithoutTiming(record))
        return BadInput("merge: seed " + std::to_string(key->seed) + " " +
                        m->variants[key->variant].name + " differs between " + it->second.second +
                        " and " + dir);
    }
  }
  merged->shard = Shard{};
  std::string checks_error;
  const std::optional<Checks> checks =
      Checks::Prepare(check_options, *merged, out_text, &checks_error);
  if (!checks) return BadInput("merge: " + checks_error);
  std::vector<nlohmann::json> records;
  for (const auto& [key, entry] : episodes) records.push_back(entry.first);
  records = SortedRecords(*merged, records);

  const fs::path out(out_text);
  fs::create_directories(out);
  WriteFileAtomically(out / "batch.json", merged->ToJson().dump(2) + "\n");
  WriteFileAtomically(out / "results.jsonl", ResultsText(records));
  const size_t expected = static_cast<size_t>(merged->runs) * merged->variants.size();
  std::printf("lander mc merge: %zu episodes from %zu directories", records.size(), dirs.size());
  if (records.size() < expected)
    std::printf(", %zu of the batch missing", expected - records.size());
  std::printf("\n");
  return WriteOutputs(*merged, records, std::nullopt, backdrop, out, *checks);
}

}  // namespace lander::montecarlo
