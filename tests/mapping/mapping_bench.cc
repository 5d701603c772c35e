// speed of the maps per 640x480 frame: the planning OctoMap and the operator's TSDF, fed the
// ground-truth depth of the collapsed_block preset from 10 m, the camera moving 2.5 cm a frame
// (0.5 m/s at 20 Hz, the paper's survey) so that the maps are in their steady state.
#include <benchmark/benchmark.h>

#include <vector>

#include "autonomy/mapping/occupancy_map.h"
#include "autonomy/mapping/tsdf_map.h"
#include "render/stereo_rig.h"
#include "sim/vehicle_mjcf.h"
#include "tests/render/test_scene.h"
#include "worlds/generator.h"
#include "worlds/world_spec.h"

namespace lander::mapping {
namespace {

struct BenchFrame {
  cv::Mat depth, left;
  Eigen::Isometry3d T_W_C;
};

struct BenchSurvey {
  msgs::CameraIntrinsics intrinsics;
  std::vector<BenchFrame> frames;
};

const BenchSurvey& Frames() {
  static const BenchSurvey survey = [] {
    worlds::WorldSpec spec = worlds::Preset("collapsed_block");
    spec.seed = 5;
    render::TestScene scene = render::MakeScene(worlds::Generate(spec).mjcf);
    render::StereoRig rig(scene.model.get(), scene.camera, render::StereoRigOptions{}, 1);
    BenchSurvey s{rig.intrinsics(), {}};
    for (int i = 0; i < 8; ++i) {
      scene.PlaceLeftCamera(Eigen::Vector3d(-4.0 + 0.025 * i, 0.0, 10.0), 0.0);
      const render::StereoRenderResult r = rig.Render(scene.data.get(), 0.0);
      s.frames.push_back(
          {r.frame.depth, r.frame.left, scene.SiteInWorld(sim::mjcf_names::kStereoLeft)});
    }
    return s;
  }();
  return survey;
}

void BM_OctomapInsert(benchmark::State& state) {
  const BenchSurvey& s = Frames();
  OccupancyMap map{OccupancyMapOptions{}};
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    const BenchFrame& f = s.frames[i++ % s.frames.size()];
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

void BM_TsdfIntegrate(benchmark::State& state) {
  const BenchSurvey& s = Frames();
  TsdfMap map{TsdfMapOptions{}};
  std::size_t i = 0;
  for (auto _ : state) {
    const BenchFrame& f = s.frames[i++ % s.frames.size()];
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
  for (const BenchFrame& f : s.frames) map.Integrate(f.depth, f.left, s.intrinsics, f.T_W_C);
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
