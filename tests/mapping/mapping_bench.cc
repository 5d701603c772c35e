// speed of the maps per 640x480 frame: the planning OctoMap, the descent's top surface and the
// operator's TSDF, fed the
// ground-truth depth of the collapsed_block preset from 10 m, the camera moving 2.5 cm a frame
// (0.5 m/s at 20 Hz, the paper's survey) so that the maps are in their steady state.
#include <benchmark/benchmark.h>

#include <vector>

#include "autonomy/mapping/occupancy_map.h"
#include "autonomy/mapping/surface_map.h"
#include "autonomy/mapping/tsdf_map.h"
#include "tests/render/test_scene.h"
#include "tests/support/survey.h"

namespace lander::mapping {
namespace {

struct BenchSurvey {
  msgs::CameraIntrinsics intrinsics;
  std::vector<test_support::PosedFrame> frames;
};

const BenchSurvey& Frames() {
  static const BenchSurvey survey = [] {
    render::TestScene scene =
        render::MakeScene(test_support::GenerateSurveyWorld({"collapsed_block", 5}).mjcf);
    std::vector<Eigen::Vector3d> positions;
    for (int i = 0; i < 8; ++i) positions.emplace_back(-4.0 + 0.025 * i, 0.0, 10.0);
    BenchSurvey s;
    test_support::RenderPosedSurvey(scene, positions, {}, [&](const test_support::SurveyFrame& f) {
      s.intrinsics = f.rendered.frame.intrinsics;
      s.frames.push_back({f.rendered.frame.depth, f.rendered.frame.left, f.T_W_C});
    });
    return s;
  }();
  return survey;
}

void BM_OctomapInsert(benchmark::State& state) {
  const BenchSurvey& s = Frames();
  OccupancyMap map{OccupancyMapOptions{}};
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    const test_support::PosedFrame& f = s.frames[i++ % s.frames.size()];
    points += map.Insert(f.depth, s.intrinsics, f.T_W_C);
  }
  state.counters["points"] = static_cast<double>(points) / state.iterations();
  state.counters["leaves"] = static_cast<double>(map.tree().getNumLeafNodes());
  state.counters["MB"] = map.tree().memoryUsage() / 1e6;
}
BENCHMARK(BM_OctomapInsert)
    ->Name("Mapping/OctomapInsert")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_SurfaceInsert(benchmark::State& state) {
  const BenchSurvey& s = Frames();
  SurfaceMap map{SurfaceMapOptions{}};
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    const test_support::PosedFrame& f = s.frames[i++ % s.frames.size()];
    points += map.Insert(f.depth, s.intrinsics, f.T_W_C);
  }
  state.counters["points"] = static_cast<double>(points) / state.iterations();
  state.counters["cells"] = static_cast<double>(map.cells_seen());
  state.counters["MB"] = map.memory_bytes() / 1e6;
}
BENCHMARK(BM_SurfaceInsert)
    ->Name("Mapping/SurfaceInsert")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_TsdfIntegrate(benchmark::State& state) {
  const BenchSurvey& s = Frames();
  TsdfMap map{TsdfMapOptions{}};
  std::size_t i = 0;
  for (auto _ : state) {
    const test_support::PosedFrame& f = s.frames[i++ % s.frames.size()];
    benchmark::DoNotOptimize(map.Integrate(f.depth, f.left, s.intrinsics, f.T_W_C));
  }
  state.counters["blocks"] = static_cast<double>(map.blocks());
  state.counters["MB"] = map.memory_bytes() / 1e6;
}
BENCHMARK(BM_TsdfIntegrate)
    ->Name("Mapping/TsdfIntegrate")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// marching cubes over the blocks one frame allocates
void BM_TsdfExtractMesh(benchmark::State& state) {
  const BenchSurvey& s = Frames();
  TsdfMap map{TsdfMapOptions{}};
  for (const test_support::PosedFrame& f : s.frames)
    map.Integrate(f.depth, f.left, s.intrinsics, f.T_W_C);
  std::size_t vertices = 0;
  for (auto _ : state) vertices = map.ExtractMesh().vertices_W.size();
  state.counters["vertices"] = static_cast<double>(vertices);
}
BENCHMARK(BM_TsdfExtractMesh)
    ->Name("Mapping/TsdfExtractMesh")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace lander::mapping
