// Detector/Paper/640x480 and Detector/Px4/640x480: one frame through the whole chain (costmaps,
// decision map, dense sites, global list insert, clustering of a realistic list), with per-stage
// counters in ms (the paper's Table I) and the peak extra memory of a cold frame.
// Detector/Paper/640x480/noisy: the same frame through a stereo camera's noise (0.1 px of
// disparity, sigma_z ~ 0.2 m at 10 m), where the geometry is estimated at the footprint's scale.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <string>

#include "autonomy/perception/paper_detector.h"
#include "autonomy/perception/site_pipeline.h"
#include "tests/support/camera_poses.h"
#include "tests/support/detector_frame.h"
#include "tests/support/ray_caster.h"
#include "tests/support/stereo_noise.h"

namespace lander::perception {
namespace {

// a rubble field beside open ground, a flat-roofed block and two crates, seen from 10 m
struct BenchScene {
  FrameInput frame;
  FrameInput noisy;               // the frame with stereo noise
  std::vector<DenseSite> survey;  // the global list of a 40 x 40 m survey before this frame
};

const BenchScene& Scene() {
  static const BenchScene scene = [] {
    BenchScene s;
    test_support::Scene world;
    world.planes.push_back(test_support::Plane{});
    world.columns = test_support::RandomColumns({-7.5, -5.5}, 30, 55, 0.2, 0.6, 11);  // 6 x 11 m
    world.boxes.push_back({{1.0, -4.0, 0.0}, {5.0, 0.0, 2.0}});                       // a roof
    world.boxes.push_back({{2.0, 2.0, 0.0}, {2.5, 2.5, 0.5}});
    world.boxes.push_back({{-1.0, 3.0, 0.0}, {-0.2, 3.6, 0.8}});
    s.frame = test_support::SceneFrame(world, msgs::CameraIntrinsics::FromFovy(640, 480, 60.0),
                                       test_support::LookingDown({0.0, 0.0, 10.0}, 3.0), 0.5);
    s.noisy = s.frame;
    s.noisy.depth = s.frame.depth.clone();
    test_support::AddStereoNoise(s.noisy.depth, s.frame.intrinsics.fx, 0.12, 0.1, 5);
    // 0.2 m sites over a 40 x 40 m area east of the frame, flat 5 m blocks at random heights
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> block_z(0.0, 3.0);
    std::map<std::pair<int, int>, double> z;
    for (double x = 10.0; x < 50.0; x += 0.2)
      for (double y = -20.0; y < 20.0; y += 0.2) {
        const auto key = std::make_pair(static_cast<int>(x / 5), static_cast<int>((y + 20) / 5));
        if (!z.count(key)) z[key] = block_z(rng);
        DenseSite d;
        d.p_W = {x, y, z[key]};
        d.score = 0.8f;
        s.survey.push_back(d);
      }
    return s;
  }();
  return scene;
}

double StatusKb(const char* field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(field, 0) == 0) return std::stod(line.substr(std::string(field).size()));
  return 0.0;
}

// peak extra resident memory (MB) of one cold frame through a fresh pipeline whose list already
// holds the survey, measured in a forked child: mallopt fixes the mmap threshold there so every
// large buffer is its own mapping (counted while alive), and clear_refs resets VmHWM
double PeakExtraMb(const PerceptionOptions& options, const FrameInput& frame) {
  int fd[2];
  if (pipe(fd) != 0) return -1.0;
  const pid_t pid = fork();
  if (pid == 0) {
    mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    SitePipeline pipeline(options);
    pipeline.site_map().Insert(Scene().survey, -1);
    std::ofstream("/proc/self/clear_refs") << "5";
    const double before = StatusKb("VmRSS:");
    pipeline.Process(frame);
    const double mb = (StatusKb("VmHWM:") - before) / 1024.0;
    if (write(fd[1], &mb, sizeof mb) != sizeof mb) _exit(1);
    _exit(0);
  }
  double mb = -1.0;
  if (read(fd[0], &mb, sizeof mb) != sizeof mb) mb = -1.0;
  close(fd[0]);
  close(fd[1]);
  waitpid(pid, nullptr, 0);
  return mb;
}

void RunDetector(benchmark::State& state, DetectorKind kind, bool noisy = false) {
  const BenchScene& scene = Scene();
  const FrameInput& frame = noisy ? scene.noisy : scene.frame;
  PerceptionOptions options;
  options.detector = kind;
  const double peak_mb = PeakExtraMb(options, frame);

  SitePipeline pipeline(options);
  pipeline.site_map().Insert(scene.survey, -1);
  std::map<std::string, double> stage_ms, stage_cpu;
  std::vector<std::string> order;
  PipelineResult last;
  for (auto _ : state) {
    last = pipeline.Process(frame);
    for (const StageTime& s : last.timing.stages) {
      if (!stage_ms.count(s.name)) order.push_back(s.name);
      stage_ms[s.name] += s.ms;
      stage_cpu[s.name] += s.cpu_ms;
    }
    benchmark::DoNotOptimize(last.clusters.sites.data());
  }
  const double n = static_cast<double>(state.iterations());
  double cpu_total = 0.0;
  for (const std::string& name : order) {
    state.counters["ms_" + name] = stage_ms[name] / n;
    state.counters["cpu_" + name] = stage_cpu[name] / n;
    cpu_total += stage_cpu[name] / n;
  }
  state.counters["cpu_total"] = cpu_total;
  state.counters["peak_extra_MB"] = peak_mb;
  state.counters["dense_sites"] = static_cast<double>(last.frame.dense.size());
  state.counters["smoothing_box"] = last.frame.smoothing_box;
  state.counters["list_size"] = static_cast<double>(pipeline.site_map().size());
  state.counters["landing_sites"] = static_cast<double>(last.clusters.sites.size());
}

void BM_PaperDetector(benchmark::State& state) { RunDetector(state, DetectorKind::kPaper); }
void BM_Px4Detector(benchmark::State& state) { RunDetector(state, DetectorKind::kPx4); }
void BM_PaperDetectorNoisy(benchmark::State& state) {
  RunDetector(state, DetectorKind::kPaper, true);
}
BENCHMARK(BM_PaperDetector)->Name("Detector/Paper/640x480")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperDetectorNoisy)
    ->Name("Detector/Paper/640x480/noisy")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Px4Detector)->Name("Detector/Px4/640x480")->Unit(benchmark::kMillisecond);

// a frame over new ground: every dense site is a new list entry (worst case for the list)
void BM_SiteMapInsertNewFrame(benchmark::State& state) {
  const BenchScene& scene = Scene();
  PaperDetector detector;
  const FrameResult frame = detector.Detect(scene.frame);
  // a quarter of the survey keeps the untimed re-priming short
  const std::vector<DenseSite> survey(scene.survey.begin(),
                                      scene.survey.begin() + scene.survey.size() / 4);
  for (auto _ : state) {
    state.PauseTiming();
    SiteMap map;
    map.Insert(survey, -1);
    state.ResumeTiming();
    benchmark::DoNotOptimize(map.Insert(frame.dense, 0).added);
    benchmark::DoNotOptimize(map.Cluster().sites.size());
  }
  state.counters["dense_sites"] = static_cast<double>(frame.dense.size());
}
BENCHMARK(BM_SiteMapInsertNewFrame)
    ->Name("SiteMap/InsertAndCluster/NewFrame")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

}  // namespace
}  // namespace lander::perception
