#include "app/cli/run_command.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/page/gnuplot.h"
#include "app/run/episode.h"
#include "app/run/result_json.h"
#include "app/run/run_output.h"
#include "app/run/world_source.h"
#include "app/scenario/as_run.h"
#include "app/scenario/scenario.h"

namespace lander::cli {
namespace {

struct RunArguments {
  std::string scenario;
  std::optional<uint64_t> seed;
  std::string out;
  std::vector<std::string> sets;
  std::string report = "html";
};

// one progress line: rewritten in place on a terminal, a plain line every 10 s of sim time
// otherwise (a log file or a Monte Carlo child)
class ProgressLine {
 public:
  explicit ProgressLine(std::string name) : name_(std::move(name)), tty_(::isatty(2) == 1) {}

  void Show(const run::Progress& p) {
    if (!tty_ && p.t + 1e-9 < next_plain_) return;
    next_plain_ = p.t + 10.0;
    const double rtf = p.wall_s > 0.0 ? p.t / p.wall_s : 0.0;
    std::fprintf(
        stderr,
        "%slander run %s: t %6.1f/%.0f s  %-14s trigger %-11s sites %3d  alt %5.1f m  rtf %.2f%s",
        tty_ ? "\r" : "", name_.c_str(), p.t, p.time_limit, mission::ToString(p.state),
        mission::ToString(p.trigger), p.sites, p.altitude, rtf, tty_ ? "\033[K" : "\n");
    std::fflush(stderr);
    shown_ = true;
  }
  void Finish() {
    if (tty_ && shown_) std::fprintf(stderr, "\n");
  }

 private:
  std::string name_;
  bool tty_;
  bool shown_ = false;
  double next_plain_ = 0.0;
};

std::string Figure(double x, const char* format) {
  if (!std::isfinite(x)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof(text), format, x);
  return text;
}

void PrintSummary(const run::Episode& episode, const run::RunOutput& written,
                  const std::string& out) {
  const nlohmann::ordered_json& result = written.result;
  const size_t files = written.names.size();
  const run::LandingScore score = episode.Score();
  const run::EpisodeStats& stats = episode.stats();
  const run::EpisodeTiming& timing = episode.timing();
  const auto& landing = result["landing"];
  std::printf("lander run %s (seed %llu): %s%s%s\n", episode.scenario().name.c_str(),
              static_cast<unsigned long long>(episode.scenario().seed),
              score.success ? "success"
              : score.error ? "ERROR: "
                            : "FAILED: ",
              score.success ? "" : run::ToString(score.reason),
              score.success ? "" : (" (" + score.detail + ")").c_str());
  const std::string target = landing["target"] == "launch" ? std::string("the launch point")
                             : landing["chosen_site_id"].is_null()
                                 ? std::string("none")
                                 : "site " + std::to_string(landing["chosen_site_id"].get<int>()) +
                                       (score.site_gt_safe ? " (gt safe)" : " (gt unsafe)");
  std::printf(
      "  landing: %s, slope %s deg, roughness %s m, protrusion %s m, tilt %s deg, impact %s m/s, "
      "bounce %s m, %s m from the target\n",
      target.c_str(), Figure(score.slope_deg, "%.1f").c_str(),
      Figure(score.roughness_m, "%.3f").c_str(), Figure(score.protrusion_m, "%.3f").c_str(),
      Figure(score.tilt_deg, "%.1f").c_str(), Figure(score.impact_speed_mps, "%.2f").c_str(),
      Figure(score.max_bounce_m, "%.3f").c_str(), Figure(score.touchdown_error_m, "%.2f").c_str());
  std::printf(
      "  mission: trigger %s at %s s, touchdown %s s later, %s Wh; detection precision %s recall "
      "%s; estimate rmse %s m\n",
      mission::ToString(stats.trigger), Figure(stats.trigger_time, "%.1f").c_str(),
      Figure(episode.observation().touchdown_time - stats.trigger_time, "%.1f").c_str(),
      Figure(stats.energy_wh, "%.2f").c_str(),
      Figure(result["detection"]["precision"].is_null()
                 ? NAN
                 : result["detection"]["precision"].get<double>(),
             "%.2f")
          .c_str(),
      Figure(result["detection"]["recall"].is_null() ? NAN
                                                     : result["detection"]["recall"].get<double>(),
             "%.2f")
          .c_str(),
      Figure(stats.estimation_rmse_m, "%.2f").c_str());
  std::printf(
      "  %.1f s simulated in %.1f s (rtf %.2f, detector median %s ms); wrote %zu entries to %s\n",
      timing.sim_s, timing.wall_s, timing.RealTimeFactor(),
      Figure(episode.onboard().detector_timing().MedianWallMs(), "%.0f").c_str(), files,
      out.c_str());
  if (written.report_s > 0.0)
    std::printf("  episode page %s/report.html built in %.2f s (cpu %.2f s)\n", out.c_str(),
                written.report_s, written.report_cpu_s);
}

int RunScenario(const RunArguments& args) {
  const bool report = args.report == "html";
  // the page needs gnuplot: say so before minutes of flight, not after
  if (report && !page::GnuplotAvailable()) {
    std::fprintf(stderr,
                 "lander run: --report html draws its plots with gnuplot, which is not on PATH: "
                 "install Debian's gnuplot-nox (tools/setup.sh does) or pass --report none\n");
    return 2;
  }
  // bad input (the scenario, its overrides, its world files) is exit status 2, nothing written
  const scenario::LoadResult loaded = scenario::LoadScenario(args.scenario, args.sets, args.seed);
  if (!loaded.ok()) {
    for (const scenario::Diagnostic& d : loaded.diagnostics) {
      std::fprintf(stderr, "%s\n", d.ToString().c_str());
    }
    std::fprintf(stderr, "lander run: %zu problem%s in %s\n", loaded.diagnostics.size(),
                 loaded.diagnostics.size() == 1 ? "" : "s", args.scenario.c_str());
    return 2;
  }
  const scenario::Scenario& scenario = *loaded.scenario;
  worlds::World world;
  try {
    world = run::BuildWorld(scenario.world);
  } catch (const run::WorldFileError& e) {
    std::fprintf(stderr, "%s\nlander run: the world file of %s cannot be used\n",
                 e.diagnostic.ToString().c_str(), args.scenario.c_str());
    return 2;
  }
  const std::string out = args.out.empty() ? "out/" + scenario.name : args.out;

  run::RemoveStaleResult(out);
  run::Episode episode(scenario, std::move(world));
  ProgressLine line(scenario.name);
  episode.Run([&line](const run::Progress& p) { line.Show(p); });
  line.Finish();

  const scoring::DetectionScore detection = episode.Detection();
  run::RunOutputOptions output;
  output.report_html = report;
  if (report) {
    output.scenario_yaml =
        scenario::ScenarioAsRunYaml(args.scenario, args.sets, scenario, args.seed.has_value());
  }
  const run::RunOutput written = run::WriteRunDirectory(episode, detection, out, output);
  PrintSummary(episode, written, out);
  return 0;
}

}  // namespace

Command AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* run = app.add_subcommand(
      "run",
      "fly one scenario headless: the world in MuJoCo, the stereo camera, the whole on-board "
      "stack (estimation, detection, mapping, planning, control, mission); score the landing on "
      "ground truth and write DIR/result.json, the episode page DIR/report.html, the costmaps of "
      "the frame that chose the site, map.png, octomap.bt and telemetry.csv. exit 0 when the run "
      "completed (landed or not), "
      "2 on bad input, 1 on an internal error");
  run->add_option("SCENARIO", args->scenario, "scenario file (YAML, see scenarios/README.md)")
      ->required();
  run->add_option("--seed", args->seed,
                  "episode seed: replaces the file's seed and applies its randomize: section");
  run->add_option("--out", args->out, "output directory (default out/<scenario name>)");
  run->add_option("--set", args->sets,
                  "override a scenario key, path=value with a YAML value (e.g. --set "
                  "depth.mode=stereo); repeat for more")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_option("--report", args->report,
                  "html: write report.html, one self-contained page of the run (verdict, criteria, "
                  "map, time series, costmaps, scenario as run; needs gnuplot); none: skip it")
      ->check(CLI::IsMember({"html", "none"}))
      ->capture_default_str();
  return {run, [args] { return RunScenario(*args); }};
}

}  // namespace lander::cli
