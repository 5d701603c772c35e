#include "app/cli/fly_command.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "app/cli/vector_option.h"
#include "app/fly/fly_demo.h"

namespace lander::cli {
namespace {

struct FlyArguments {
  uint64_t seed = 0;
  double duration = 30.0;
  double takeoff_altitude = 3.0;
  std::vector<std::string> gotos;
  std::string wind;
  std::string out;
};

// CLI11's number checks let "nan" through; a finite positive number is what every option wants
const CLI::Validator kFinitePositive(
    [](std::string& text) -> std::string {
      try {
        size_t used = 0;
        const double x = std::stod(text, &used);
        if (used == text.size() && std::isfinite(x) && x > 0.0) return "";
      } catch (const std::exception&) {
      }
      return "expected a finite number > 0, got '" + text + "'";
    },
    "NUMBER > 0");

const CLI::Validator kVector3(
    [](std::string& text) -> std::string {
      return ParseVector3(text) ? "" : "expected x,y,z (three finite numbers), got '" + text + "'";
    },
    "X,Y,Z");

}  // namespace

Command AddFlyCommand(CLI::App& app) {
  auto args = std::make_shared<FlyArguments>();
  CLI::App* fly = app.add_subcommand(
      "fly",
      "demo flight on a flat world: take off, fly the --goto waypoints with a ground-truth "
      "position controller, hover until --duration; writes DIR/trajectory.csv and "
      "DIR/summary.json");
  fly->add_option("--seed", args->seed, "seed of every random stream (sensors, gusts)")
      ->capture_default_str();
  fly->add_option("--duration", args->duration, "seconds of simulated time")
      ->check(kFinitePositive)
      ->capture_default_str();
  fly->add_option("--takeoff-altitude", args->takeoff_altitude,
                  "metres to climb straight up before the first waypoint")
      ->check(kFinitePositive)
      ->capture_default_str();
  fly->add_option("--goto", args->gotos,
                  "waypoint x,y,z in metres (ENU world, origin at launch); repeat for more")
      ->check(kVector3)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  fly->add_option("--wind", args->wind, "steady wind vx,vy,vz in m/s; gusts scale with its speed")
      ->check(kVector3);
  fly->add_option("--out", args->out, "output directory (created if missing)")->required();

  return {fly, [args]() -> int {
            fly::FlyOptions options;
            options.seed = args->seed;
            options.duration = args->duration;
            options.takeoff_altitude = args->takeoff_altitude;
            for (const std::string& text : args->gotos)
              options.waypoints_W.push_back(*ParseVector3(text));
            if (!args->wind.empty()) options.wind_W = *ParseVector3(args->wind);

            const fly::FlyResult result = fly::RunFly(options);
            fly::WriteFlyOutputs(result, args->out);
            std::printf("lander fly: %s, wrote %s/trajectory.csv and %s/summary.json\n",
                        result.summary["status"].get<std::string>().c_str(), args->out.c_str(),
                        args->out.c_str());
            return result.ok ? 0 : 1;
          }};
}

}  // namespace lander::cli
