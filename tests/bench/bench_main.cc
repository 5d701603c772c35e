#include <benchmark/benchmark.h>

#include "sim/mujoco_model.h"

int main(int argc, char** argv) {
  lander::sim::InstallMujocoHandlers();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
