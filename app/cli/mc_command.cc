#include "app/cli/mc_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "app/cli/mc_checks.h"
#include "app/cli/mc_slurm_command.h"
#include "app/montecarlo/batch.h"
#include "app/run/grader.h"
#include "app/run/world_source.h"
#include "app/scenario/scenario.h"
#include "worlds/generator.h"
#include "worlds/ground_truth.h"

namespace lander::cli {
namespace {

namespace mc = lander::montecarlo;

struct McArguments {
  mc::BatchOptions batch;
  std::string shard = "1/1";
  std::string compare;
  std::string sweep;
  std::string keep = "failed";
  std::string progress = "auto";
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  mc::CheckOptions merge_checks;
};

// the scenario's world (of the first variant at seed0) and its ground-truth safety map, with the
// seeds that fly in that same world (all of them unless randomize: varies the world seed)
std::optional<mc::SafetyBackdrop> ScenarioBackdrop(const mc::Manifest& manifest) {
  const std::vector<std::string>& sets = manifest.variants.front().sets;
  const scenario::LoadResult first =
      scenario::LoadScenario(manifest.scenario, sets, manifest.seed0);
  if (!first.ok()) throw std::runtime_error(first.diagnostics.front().ToString());
  const scenario::WorldSource& source = first.scenario->world;
  const worlds::World world = run::BuildWorld(source);
  // the same safety rule the episodes are scored with
  const worlds::GroundTruth truth = worlds::GroundTruth::FromWorld(
      world.mjcf, world.area, run::GraderTruthOptions(*first.scenario));

  mc::SafetyBackdrop backdrop;
  backdrop.safe = truth.safety().safe;
  backdrop.height = truth.height();
  backdrop.frame = truth.frame();
  backdrop.caption =
      source.kind == scenario::WorldSource::Kind::kPreset
          ? "World '" + source.preset + "' (world seed " + std::to_string(source.spec.seed) + ")"
          : "The scenario's world";
  if (first.scenario->randomize.world_seed && source.kind != scenario::WorldSource::Kind::kMjcf) {
    // only the episodes that flew over this very world belong on its map
    std::set<uint64_t> seeds;
    for (int i = 0; i < manifest.runs; ++i) {
      const uint64_t seed = manifest.seed0 + static_cast<uint64_t>(i);
      const scenario::LoadResult r = scenario::LoadScenario(manifest.scenario, sets, seed);
      if (r.ok() && r.scenario->world.spec.seed == source.spec.seed) seeds.insert(seed);
    }
    backdrop.seeds = seeds;
  }
  return backdrop;
}

int RunMc(McArguments& args, CLI::App* merge, const McSlurmCommands& slurm) {
  if (merge->parsed())
    return mc::MergeBatches(args.merge_dirs, args.merge_out, ScenarioBackdrop, args.merge_checks);
  if (slurm.status->parsed()) return RunMcStatus(slurm);

  mc::BatchOptions& batch = args.batch;
  std::string error;
  if (batch.scenario.empty()) {
    std::fprintf(stderr,
                 "lander mc: SCENARIO is required (or: lander mc merge DIR... --out DIR)\n");
    return 2;
  }
  const std::optional<mc::Shard> shard = mc::ParseShard(args.shard, &error);
  if (!shard) {
    std::fprintf(stderr, "lander mc: %s\n", error.c_str());
    return 2;
  }
  batch.shard = *shard;
  if (!args.compare.empty()) {
    batch.compare = mc::ParseVariantAxis(args.compare, false, &error);
    if (!batch.compare) {
      std::fprintf(stderr, "lander mc: %s\n", error.c_str());
      return 2;
    }
  }
  if (!args.sweep.empty()) {
    batch.sweep = mc::ParseVariantAxis(args.sweep, true, &error);
    if (!batch.sweep) {
      std::fprintf(stderr, "lander mc: %s\n", error.c_str());
      return 2;
    }
  }
  batch.keep = *mc::ParseKeep(args.keep);  // CLI11 has checked the name
  batch.progress_bar =
      args.progress == "bar" || (args.progress == "auto" && ::isatty(STDERR_FILENO));
  if (batch.out.empty()) batch.out = "mc_" + std::filesystem::path(batch.scenario).stem().string();

  // bad input found by the scenario loader (in the file, a --set, a --compare or --sweep value)
  // is reported once here, not by every episode
  for (const mc::Variant& variant : mc::MakeManifest(batch).variants) {
    const scenario::LoadResult check = scenario::LoadScenario(batch.scenario, variant.sets);
    if (!check.ok()) {
      for (const scenario::Diagnostic& d : check.diagnostics)
        std::fprintf(stderr, "%s\n", d.ToString().c_str());
      return 2;
    }
  }
  if (slurm.submit->parsed()) return RunMcSubmit(slurm, batch);
  return mc::RunBatch(batch, ScenarioBackdrop);
}

}  // namespace

Command AddMcCommand(CLI::App& app) {
  auto args = std::make_shared<McArguments>();
  mc::BatchOptions& b = args->batch;
  CLI::App* cmd = app.add_subcommand(
      "mc",
      "Monte Carlo: run a scenario over many seeds, one `lander run` process per episode, and "
      "write results.jsonl, summary.json/.md, plots and report.html");
  cmd->add_option("SCENARIO", b.scenario, "scenario file (YAML)");
  cmd->add_option("--runs", b.runs, "episodes per variant: seeds seed0 .. seed0 + runs - 1")
      ->capture_default_str();
  cmd->add_option("--jobs,-j", b.jobs, "episodes running at once (worker processes)")
      ->capture_default_str();
  cmd->add_option("--seed0", b.seed0, "first seed")->capture_default_str();
  cmd->add_option("--out", b.out, "output directory (default mc_<scenario name>)");
  cmd->add_flag("--resume", b.resume, "continue the batch in --out: run only unrecorded seeds");
  cmd->add_option("--shard", args->shard,
                  "K/M: run only the K-th of M disjoint seed subsets (seed0 + i with i mod M = "
                  "K - 1), for `lander mc merge`")
      ->capture_default_str();
  cmd->add_option("--set", b.sets, "path=value override for every episode; repeat for more");
  cmd->add_option("--compare", args->compare,
                  "path=v1,v2,...: run the same seeds for each value and compare them pairwise "
                  "(McNemar exact test), e.g. detector.kind=paper,px4");
  cmd->add_option("--sweep", args->sweep,
                  "path=v1,v2,...: numeric values; success rate against the value, e.g. "
                  "wind.speed=0,2,4,6");
  cmd->add_option("--timeout", b.timeout_s, "s of wall clock per episode before it is killed")
      ->capture_default_str();
  cmd->add_option("--memory-limit-mb", b.memory_limit_mb,
                  "address-space limit per episode in MB (0 = none)")
      ->capture_default_str();
  cmd->add_option("--keep", args->keep, "episode folders kept: all, failed (and errors), none")
      ->check(CLI::IsMember({"all", "failed", "none"}))
      ->capture_default_str();
  cmd->add_option("--progress", args->progress,
                  "auto (a bar on a terminal, lines elsewhere), bar or lines")
      ->check(CLI::IsMember({"auto", "bar", "lines"}))
      ->capture_default_str();
  AddCheckOptions(cmd, &b.checks);
  // internal: the program run as `PROGRAM run SCENARIO --seed N --out DIR ...` (tests use a fake)
  cmd->add_option("--episode-command", b.episode_command)->group("");

  CLI::App* merge = cmd->add_subcommand(
      "merge", "merge the results of shard directories of one batch into one, with its summary");
  merge->add_option("DIR", args->merge_dirs, "batch directories (--shard K/M outputs)")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", args->merge_out, "output directory")->required();
  AddCheckOptions(merge, &args->merge_checks);
  const Command compare = AddMcCompareCommand(cmd);

  const McSlurmCommands slurm = AddMcSlurmCommands(cmd);

  return {cmd, [args, merge, compare, slurm] {
            return compare.app->parsed() ? compare.run() : RunMc(*args, merge, slurm);
          }};
}

}  // namespace lander::cli
