#include <benchmark/benchmark.h>

#include "app/fly/demo_pilot.h"
#include "sim/simulator.h"

namespace lander::sim {
namespace {

// physics + flight controller + sensor models, hovering over the flat world: steps per second
void BM_StepVehicle(benchmark::State& state) {
  SimOptions options;
  options.start.p_W = Eigen::Vector3d(0, 0, 3);
  Simulator sim(options, FlatWorld());
  msgs::AttitudeThrustSetpoint hover;
  hover.mode = msgs::AttitudeThrustSetpoint::Mode::kAttitude;
  hover.thrust = options.vehicle.mass * kGravity;
  sim.SetSetpoint(hover);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.Step());
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] =
      benchmark::Counter(state.iterations() * sim.timestep(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepVehicle)->Name("Sim/StepVehicle");

}  // namespace
}  // namespace lander::sim
