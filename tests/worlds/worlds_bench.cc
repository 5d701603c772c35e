#include <benchmark/benchmark.h>

#include "worlds/generator.h"
#include "worlds/ground_truth.h"

namespace lander::worlds {
namespace {

// a whole 60 m x 60 m preset: textures, ground, buildings, clutter, debris, mjcf text
void BM_Generate(benchmark::State& state, const std::string& preset) {
  const WorldSpec spec = Preset(preset);
  for (auto _ : state) {
    World world = Generate(spec);
    benchmark::DoNotOptimize(world.mjcf.worldbody.data());
  }
  state.SetLabel("60 m x 60 m");
}
BENCHMARK_CAPTURE(BM_Generate, collapsed_block, std::string("collapsed_block"))
    ->Name("Worlds/Generate/collapsed_block")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Generate, rubble_field, std::string("rubble_field"))
    ->Name("Worlds/Generate/rubble_field")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Generate, flat_control, std::string("flat_control"))
    ->Name("Worlds/Generate/flat_control")
    ->Unit(benchmark::kMillisecond);

// compile + ray-cast height map (0.05 m, 1.44 M cells) + safety map of a preset
void BM_GroundTruth(benchmark::State& state) {
  const World world = Generate(Preset("collapsed_block"));
  for (auto _ : state) {
    GroundTruth gt = GroundTruth::FromWorld(world.mjcf, world.area, GroundTruthOptions{});
    benchmark::DoNotOptimize(gt.SafeFraction());
  }
}
BENCHMARK(BM_GroundTruth)
    ->Name("Worlds/GroundTruth/collapsed_block")
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lander::worlds
