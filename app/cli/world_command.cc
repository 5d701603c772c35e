#include "app/cli/world_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "app/cli/vector_option.h"
#include "render/depth_image_io.h"
#include "render/stereo_matcher.h"
#include "render/stereo_rig.h"
#include "sim/simulator.h"
#include "worlds/generator.h"
#include "worlds/ground_truth_io.h"
#include "worlds/imported_mesh.h"
#include "worlds/mesh_import.h"
#include "worlds/world_spec.h"

namespace lander::cli {
namespace {

struct WorldArguments {
  std::string preset = "collapsed_block";
  std::string mesh;
  bool mesh_as_object = false;
  double mesh_scale = 1.0;
  bool mesh_y_up = false;
  uint64_t seed = 0;
  std::vector<std::string> sets;
  std::string camera_pose;
  std::string out;
};

// "x,y,z" or "x,y,z,yaw": the stereo rig's centre in W (m) and its heading (rad)
bool ParseCameraPose(const std::string& text, Eigen::Vector3d* p_W, double* yaw) {
  const size_t commas = std::count(text.begin(), text.end(), ',');
  const size_t split = commas == 3 ? text.rfind(',') : text.size();
  const std::optional<Eigen::Vector3d> p = ParseVector3(text.substr(0, split));
  if (!p || (commas != 2 && commas != 3)) return false;
  *p_W = *p;
  if (commas == 2) return true;
  // the heading alone: reuse the strict parser on "yaw,0,0"
  const std::optional<Eigen::Vector3d> y = ParseVector3(text.substr(split + 1) + ",0,0");
  if (!y) return false;
  *yaw = y->x();
  return true;
}

void Check(const render::WriteResult& result) {
  if (!result.ok()) throw std::runtime_error(result.message);
}

// one stereo frame of the world from a vehicle hovering with its rig centre at p_W
void WriteStereoFrame(const worlds::World& world, const Eigen::Vector3d& p_W, double yaw,
                      uint64_t seed, const std::filesystem::path& dir) {
  sim::SimOptions options;
  options.seed = seed;
  options.start.yaw = yaw;
  // the model puts the feet at start.p_W, the body gear_height (+1 mm) above, the rig drop below
  options.start.p_W =
      p_W + Eigen::Vector3d(0, 0, options.camera.drop - options.vehicle.gear_height - 1e-3);
  sim::Simulator sim(options, world.mjcf);
  render::StereoRig rig(sim.model(), options.camera, render::StereoRigOptions{}, seed);
  const render::StereoRenderResult gt = rig.Render(sim.mutable_data(), 0.0);
  if (!gt.status.ok()) throw std::runtime_error("rendering the stereo frame: " + gt.status.message);
  const msgs::StereoFrame& frame = gt.frame;
  const render::StereoRigOptions& rig_options = rig.options();
  render::StereoMatcher matcher(rig_options.matcher);
  const cv::Mat stereo = matcher.Depth(frame.left, frame.right, frame.intrinsics.fx, frame.baseline,
                                       rig_options.d_min, rig_options.d_max);
  const double d_min = rig_options.d_min, d_max = rig_options.d_max;
  Check(render::WriteImage((dir / "left.png").string(), frame.left));
  Check(render::WriteImage((dir / "right.png").string(), frame.right));
  Check(render::WriteDepthTiff((dir / "depth_gt.tiff").string(), frame.depth));
  Check(render::WriteDepthTiff((dir / "depth_stereo.tiff").string(), stereo));
  Check(render::WriteDepthPreviewPng((dir / "depth_gt.png").string(), frame.depth, d_min, d_max));
  Check(render::WriteDepthPreviewPng((dir / "depth_stereo.png").string(), stereo, d_min, d_max));
}

int RunWorld(const WorldArguments& args) {
  // bad input (preset, overrides, pose, mesh file) is exit status 2, before anything is written
  worlds::WorldSpec spec;
  worlds::TriangleMesh mesh;
  Eigen::Vector3d camera_p_W(0, 0, 10);
  double yaw = 0.0;
  try {
    spec = worlds::Preset(args.mesh.empty() ? args.preset : "flat_control");
    spec.seed = args.seed;
    worlds::ApplyOverrides(spec, args.sets);
    if (!args.camera_pose.empty() && !ParseCameraPose(args.camera_pose, &camera_p_W, &yaw)) {
      throw std::invalid_argument("--camera-pose: expected x,y,z or x,y,z,yaw, got '" +
                                  args.camera_pose + "'");
    }
    if (!args.mesh.empty()) {
      worlds::MeshLoadOptions load;
      load.scale = args.mesh_scale;
      load.y_up = args.mesh_y_up;
      mesh = worlds::LoadMesh(args.mesh, load);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lander world: %s\n", e.what());
    return 2;
  }

  const worlds::World world =
      args.mesh.empty()
          ? worlds::Generate(spec)
          : worlds::WorldAroundMesh(mesh, !args.mesh_as_object, worlds::MeshPlacement{}, spec);
  if (args.camera_pose.empty()) camera_p_W.head<2>() = world.area.center();

  // everything goes to a sibling folder first and is renamed into place, so a failure never
  // leaves a half-written output
  const std::filesystem::path out(args.out);
  const std::filesystem::path partial = out.string() + ".partial";
  std::filesystem::remove_all(partial);
  std::filesystem::create_directories(partial);
  try {
    const worlds::GroundTruth truth =
        worlds::WriteWorldDirectory(world, worlds::GroundTruthOptions{}, partial);
    WriteStereoFrame(world, camera_p_W, yaw, args.seed, partial);
    std::filesystem::remove_all(out);
    std::filesystem::rename(partial, out);
    std::printf("lander world: wrote %s (safe fraction %.1f%%)\n", out.c_str(),
                100.0 * truth.SafeFraction());
  } catch (...) {
    std::filesystem::remove_all(partial);
    throw;
  }
  return 0;
}

}  // namespace

Command AddWorldCommand(CLI::App& app) {
  auto args = std::make_shared<WorldArguments>();
  CLI::App* world = app.add_subcommand(
      "world",
      "generate a rubble world (or one around an imported mesh) and write world.xml with its "
      "assets, ground-truth height and safety maps, a top-down preview and one stereo frame");
  std::string presets;
  for (const std::string& name : worlds::PresetNames())
    presets += (presets.empty() ? "" : ", ") + name;
  world->add_option("--preset", args->preset, "world preset: " + presets)->capture_default_str();
  world->add_option(
      "--mesh", args->mesh,
      "import this mesh (obj, ply, stl, gltf/glb, 3ds, ... anything assimp reads) as the "
      "terrain of a flat_control-sized world");
  world->add_flag("--mesh-as-object", args->mesh_as_object,
                  "place the mesh as an object on the ground instead of using it as terrain");
  world->add_option("--mesh-scale", args->mesh_scale, "metres per unit of the mesh file")
      ->capture_default_str();
  world->add_flag("--mesh-y-up", args->mesh_y_up, "the mesh file is +y up (turn it to +z)");
  world->add_option("--seed", args->seed, "seed of the world's random draws")
      ->capture_default_str();
  world->add_option(
      "--set", args->sets,
      "override a world field, key=value (e.g. --set building_count=6); repeat for more");
  world->add_option(
      "--camera-pose", args->camera_pose,
      "stereo rig centre x,y,z[,yaw] in m (and rad) for the stereo frame; default 10 m above "
      "the centre of the area");
  world->add_option("--out", args->out, "output directory")->required();

  return {world, [args] { return RunWorld(*args); }};
}

}  // namespace lander::cli
