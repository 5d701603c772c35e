#include "app/cli/validate_command.h"

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/run/world_source.h"
#include "app/scenario/scenario.h"
#include "app/scenario/schema_docs.h"
#include "render/depth_mode.h"

namespace lander::cli {
namespace {

struct ValidateArguments {
  std::string file;
  std::vector<std::string> sets;
  std::optional<uint64_t> seed;
  bool schema = false;
};

const char* WorldKind(const scenario::WorldSource& world) {
  switch (world.kind) {
    case scenario::WorldSource::Kind::kPreset:
      return "preset";
    case scenario::WorldSource::Kind::kMesh:
      return "mesh";
    case scenario::WorldSource::Kind::kMjcf:
      return "mjcf";
  }
  return "?";
}

int RunValidate(const ValidateArguments& args) {
  if (args.schema) {
    std::fputs(scenario::SchemaMarkdown().c_str(), stdout);
    return 0;
  }
  if (args.file.empty()) {
    std::fprintf(stderr, "lander validate: a scenario FILE is required\n");
    return 2;
  }
  const scenario::LoadResult result = scenario::LoadScenario(args.file, args.sets, args.seed);
  if (!result.ok()) {
    for (const scenario::Diagnostic& d : result.diagnostics) {
      std::fprintf(stderr, "%s\n", d.ToString().c_str());
    }
    std::fprintf(stderr, "lander validate: %zu problem%s in %s\n", result.diagnostics.size(),
                 result.diagnostics.size() == 1 ? "" : "s", args.file.c_str());
    return 2;
  }
  const scenario::Scenario& s = *result.scenario;
  // a mesh or mjcf world is read and compiled now (a preset is generated from checked fields)
  if (s.world.kind != scenario::WorldSource::Kind::kPreset) {
    try {
      run::BuildWorld(s.world);
    } catch (const run::WorldFileError& e) {
      std::fprintf(stderr, "%s\nlander validate: the world file of %s cannot be used\n",
                   e.diagnostic.ToString().c_str(), args.file.c_str());
      return 2;
    }
  }
  const std::string world = s.world.kind == scenario::WorldSource::Kind::kPreset
                                ? s.world.preset
                                : std::string(WorldKind(s.world));
  std::printf("%s: OK (%s: world %s, depth %s, detector %s, trigger %s, seed %llu)\n",
              args.file.c_str(), s.name.c_str(), world.c_str(),
              std::string(render::DepthModeName(s.depth.depth_mode)).c_str(),
              perception::ToString(s.onboard.perception.detector), scenario::ToString(s.trigger),
              static_cast<unsigned long long>(s.seed));
  return 0;
}

}  // namespace

Command AddValidateCommand(CLI::App& app) {
  auto args = std::make_shared<ValidateArguments>();
  CLI::App* validate = app.add_subcommand(
      "validate",
      "check a scenario file: every problem as FILE:LINE:COLUMN: message (exit 2), else OK");
  validate->add_option("file", args->file, "scenario file (YAML, see scenarios/README.md)");
  validate->add_option("--set", args->sets,
                       "override a key before validation, path=value (e.g. --set wind.speed=4, "
                       "--set detector=px4); repeat for more");
  validate->add_option("--seed", args->seed,
                       "episode seed: also check the scenario with its randomize: section applied");
  validate->add_flag("--schema", args->schema,
                     "print the reference of every key (markdown) instead");
  return {validate, [args] { return RunValidate(*args); }};
}

}  // namespace lander::cli
