// speed of the maps per 640x480 frame: the planning OctoMap, the descent's top surface and the
// operator's TSDF, fed the
// ground-truth depth of the collapsed_block preset from 10 m, the camera moving 2.5 cm a frame
// (0.5 m/s at 20 Hz, the paper's survey) so that the maps are in their steady state.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "autonomy/mapping/occupancy_map.h"
#include "autonomy/mapping/surface_map.h"
#include "autonomy/mapping/tsdf_map.h"
#include "sim/camera_options.h"
#include "tests/render/test_scene.h"
#include "tests/support/camera_poses.h"
#include "tests/support/lawn_mower.h"
#include "tests/support/ray_caster.h"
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

// the maps at the end of a whole survey against its start (issue #17): 100 m x 100 m flown in
// lanes 8 m apart at 10 m, a frame every 1 m, so the footprints (15 x 11.5 m) cover all of it.
// the ground is ray-cast analytically, not rendered by mujoco (a 100 m world renders slowly and
// the maps see only depth and poses), and slopes 2 deg so that it crosses the voxel layers
// instead of lying on a block face. one iteration flies the survey and its time is the sum of the
// insertions; start is the first kWindow frames, end the last: the median insertion time of each
// and the map's memory after each. the TSDF's memory is its resident blocks (it spills those past
// resident_radius to a file): also their peak over the survey, and at the end the whole survey's
// mesh, its time and the voxel memory held while meshing (mesh_peak_MB: resident + one tile)
constexpr std::size_t kWindow = 50;

// "" or why the frame failed (the TSDF's spill file)
std::string Fuse(OccupancyMap& map, const test_support::Image& image,
                 const msgs::CameraIntrinsics& k, const Eigen::Isometry3d& T_W_C) {
  map.Insert(image.depth, k, T_W_C);
  return "";
}
std::string Fuse(TsdfMap& map, const test_support::Image& image, const msgs::CameraIntrinsics& k,
                 const Eigen::Isometry3d& T_W_C) {
  return map.Integrate(image.depth, image.left, k, T_W_C).message;
}

double MemoryMB(const OccupancyMap& map) { return map.tree().memoryUsage() / 1e6; }
double MemoryMB(const TsdfMap& map) { return map.memory_bytes() / 1e6; }

// after each frame, the TSDF only (octomap's memoryUsage walks its tree)
void Observe(const OccupancyMap&, double&) {}
void Observe(const TsdfMap& map, double& peak_mb) { peak_mb = std::max(peak_mb, MemoryMB(map)); }

void Finish(const OccupancyMap&, benchmark::State&) {}
void Finish(const TsdfMap& map, benchmark::State& state) {
  state.counters["spilled_blocks"] = static_cast<double>(map.spilled_blocks());
  TsdfMeshStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  const TriangleMesh mesh = map.ExtractMesh(&stats);
  state.counters["mesh_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  state.counters["mesh_peak_MB"] = stats.peak_bytes / 1e6;
  state.counters["mesh_tiles"] = stats.tiles;
  state.counters["mesh_vertices"] = static_cast<double>(mesh.vertices_W.size());
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

template <typename Map, typename Options>
void BM_LongSurvey(benchmark::State& state) {
  const sim::StereoCameraOptions camera;
  const msgs::CameraIntrinsics k =
      msgs::CameraIntrinsics::FromFovy(camera.width, camera.height, camera.fovy_deg);
  const test_support::Scene ground{{test_support::TiltedPlane(2.0)}, {}, {}};
  const std::vector<Eigen::Vector3d> positions = test_support::LawnMowerFrames(
      Eigen::AlignedBox2d(Eigen::Vector2d(-50.0, -50.0), Eigen::Vector2d(50.0, 50.0)), 1.0, 8.0,
      10.0);
  for (auto _ : state) {
    Map map{Options{}};
    std::vector<double> ms;
    double start_mb = 0.0, peak_mb = 0.0;
    for (const Eigen::Vector3d& p_W : positions) {
      const Eigen::Isometry3d T_W_C = test_support::LookingDown(p_W);
      const test_support::Image image = test_support::Render(ground, k, T_W_C);
      const auto t0 = std::chrono::steady_clock::now();
      const std::string error = Fuse(map, image, k, T_W_C);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (!error.empty()) {
        state.SkipWithError(error.c_str());
        return;
      }
      if (ms.size() == kWindow) start_mb = MemoryMB(map);
      Observe(map, peak_mb);
    }
    const double start_ms = Median({ms.begin(), ms.begin() + kWindow});
    const double end_ms = Median({ms.end() - kWindow, ms.end()});
    double total_ms = 0.0;
    for (double t : ms) total_ms += t;
    state.SetIterationTime(total_ms / 1e3);
    state.counters["frames"] = static_cast<double>(ms.size());
    state.counters["start_ms"] = start_ms;
    state.counters["end_ms"] = end_ms;
    state.counters["end_over_start"] = end_ms / start_ms;
    state.counters["start_MB"] = start_mb;
    state.counters["end_MB"] = MemoryMB(map);
    if (peak_mb > 0.0) state.counters["peak_MB"] = peak_mb;
    Finish(map, state);
  }
}
BENCHMARK_TEMPLATE(BM_LongSurvey, OccupancyMap, OccupancyMapOptions)
    ->Name("Mapping/LongSurvey/Octomap")
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(1);
BENCHMARK_TEMPLATE(BM_LongSurvey, TsdfMap, TsdfMapOptions)
    ->Name("Mapping/LongSurvey/Tsdf")
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(1);

}  // namespace
}  // namespace lander::mapping
