// speed of the stereo camera: rendering the pair, matching it, the depth noise model.
#include <benchmark/benchmark.h>

#include "render/depth_noise.h"
#include "render/stereo_rig.h"
#include "tests/render/test_scene.h"
#include "tests/render/textured_world.h"
#include "worlds/generator.h"
#include "worlds/world_spec.h"

namespace lander::render {
namespace {

// the textured relief 10 m below the default 640x480 rig
TestScene TenMetresUp() {
  TestScene scene = MakeScene(StereoTestWorld());
  scene.PlaceLeftCamera(Eigen::Vector3d(0.0, 0.0, 10.0));
  return scene;
}

// both views rendered and read back, left depth from the depth buffer (mode gt)
void BM_StereoPair(benchmark::State& state) {
  TestScene scene = TenMetresUp();
  StereoRig rig(scene.model.get(), scene.camera, StereoRigOptions{}, 0);
  for (auto _ : state) {
    StereoRenderResult result = rig.Render(scene.data.get(), 0.0);
    benchmark::DoNotOptimize(result.frame.depth.data);
  }
  state.counters["fps"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StereoPair)->Name("Render/StereoPair")->Unit(benchmark::kMillisecond)->UseRealTime();

// one frame as the shipped gt-depth scenarios render it, seen from 10 m over the origin: the
// collapsed_block world 30 m x 30 m with a 0.2 m ground mesh (world:30), or 200 m x 200 m with a
// 0.1 m one (world:200, a city block: 44x the ground samples, the same view). the left view and
// its depth in one pass, with the right view too (right_view:1) or not (0, what a vo on the
// depth image needs)
void BM_ScenarioFrame(benchmark::State& state) {
  worlds::WorldSpec spec = worlds::Preset("collapsed_block");
  spec.size_x = spec.size_y = static_cast<double>(state.range(0));
  spec.ground_cell = state.range(0) > 30 ? 0.1 : 0.2;
  TestScene scene = MakeScene(worlds::Generate(spec).mjcf);
  scene.PlaceLeftCamera(Eigen::Vector3d(0.0, 0.0, 10.0));
  StereoRigOptions options;
  options.right_view = state.range(1) != 0;
  options.render.shadows = options.render.reflections = options.render.skybox = false;
  StereoRig rig(scene.model.get(), scene.camera, options, 0);
  for (auto _ : state) {
    StereoRenderResult result = rig.Render(scene.data.get(), 0.0);
    benchmark::DoNotOptimize(result.frame.depth.data);
  }
  state.counters["fps"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ScenarioFrame)
    ->Name("Render/ScenarioFrame")
    ->ArgNames({"world", "right_view"})
    ->ArgsProduct({{30, 200}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// semi-global matching of one rendered pair with the default options, to metric depth
void BM_StereoDepth(benchmark::State& state) {
  TestScene scene = TenMetresUp();
  StereoRig rig(scene.model.get(), scene.camera, StereoRigOptions{}, 0);
  const msgs::StereoFrame frame = rig.Render(scene.data.get(), 0.0).frame;
  StereoMatcher matcher(StereoMatcherOptions{});
  for (auto _ : state) {
    cv::Mat depth =
        matcher.Depth(frame.left, frame.right, frame.intrinsics.fx, frame.baseline, 0.05, 20.0);
    benchmark::DoNotOptimize(depth.data);
  }
  state.counters["fps"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StereoDepth)->Name("Render/StereoDepth")->Unit(benchmark::kMillisecond)->UseRealTime();

// the gt_noise model over a full 640x480 depth image
void BM_DepthNoise(benchmark::State& state) {
  const cv::Mat depth(480, 640, CV_32F, cv::Scalar(10.0f));
  RandomStream stream(0, "bench");
  for (auto _ : state) {
    cv::Mat noisy = depth.clone();
    AddAxialNoise(DepthNoiseOptions{}, stream, &noisy);
    benchmark::DoNotOptimize(noisy.data);
  }
}
BENCHMARK(BM_DepthNoise)->Name("Render/DepthNoise")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lander::render
