#include "tests/scoring/survey.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/scoring/safety_grid.h"
#include "autonomy/perception/site_pipeline.h"
#include "sim/mujoco_model.h"
#include "sim/vehicle_mjcf.h"
#include "sim/vehicle_options.h"
#include "tests/render/test_scene.h"
#include "worlds/ground_truth.h"

namespace lander::scoring {
namespace {

// the vehicle in `world`, posed by hand and never stepped. nothing collides, so the contact
// buffers are shrunk: mujoco 2.2 sizes dense constraint matrices njmax^2, and the simulator's
// njmax of 8000 makes each mjData half a gigabyte, cleared page by page (seconds per load here).
// if the simulator's mjcf changes and the pattern is gone, the model loads as it is, only slower
render::TestScene CameraScene(const sim::WorldMjcf& world) {
  render::TestScene scene;
  std::string mjcf =
      sim::BuildMjcf(world, sim::VehicleOptions{}, scene.camera, sim::StartPose{}, 0.002);
  const std::string big = "njmax=\"8000\"";
  if (const size_t at = mjcf.find(big); at != std::string::npos)
    mjcf.replace(at, big.size(), "njmax=\"200\"");
  scene.model = sim::LoadMjcf(mjcf, world.files, "survey model");
  scene.data.reset(mj_makeData(scene.model.get()));
  mj_forward(scene.model.get(), scene.data.get());
  return scene;
}

}  // namespace

std::vector<Eigen::Vector3d> LawnMower(const Eigen::AlignedBox2d& area,
                                       const Eigen::Vector2d& spacing, double altitude) {
  std::vector<Eigen::Vector3d> positions;
  int lane = 0;
  for (double y = area.min().y(); y <= area.max().y() + 1e-9; y += spacing.y(), ++lane) {
    std::vector<double> xs;
    for (double x = area.min().x(); x <= area.max().x() + 1e-9; x += spacing.x()) xs.push_back(x);
    if (lane % 2 == 1) std::reverse(xs.begin(), xs.end());
    for (double x : xs) positions.emplace_back(x, y, altitude);
  }
  return positions;
}

SurveyResult Survey(const sim::WorldMjcf& world, const Eigen::AlignedBox2d& truth_area,
                    const std::vector<Eigen::Vector3d>& left_camera_positions,
                    const SurveyOptions& options) {
  const worlds::GroundTruth truth =
      worlds::GroundTruth::FromWorld(world, truth_area, worlds::GroundTruthOptions{});
  const perception::SafetyGrid grid = SafetyGridFromTruth(truth);
  const double footprint = truth.options().safety.footprint_radius;

  render::TestScene scene = CameraScene(world);
  render::StereoRig rig(scene.model.get(), scene.camera, options.rig, 1);
  const std::optional<perception::PerceptionOptions> preset = perception::Preset(options.preset);
  if (!preset) throw std::invalid_argument("survey: no preset " + options.preset);
  perception::PerceptionOptions paper_options = *preset;
  perception::PerceptionOptions px4_options = paper_options;
  px4_options.detector = perception::DetectorKind::kPx4;
  perception::SitePipeline paper(paper_options), px4(px4_options);
  SeenMask seen(grid, HeightGridFromTruth(truth));

  SurveyResult result;
  for (const Eigen::Vector3d& p_W : left_camera_positions) {
    scene.PlaceLeftCamera(p_W, 0.0);
    const render::StereoRenderResult frame = rig.Render(scene.data.get(), 0.05 * result.frames);
    if (!frame.status.ok()) throw std::runtime_error("survey: a frame did not render");
    perception::FrameInput input;
    input.depth = frame.frame.depth;
    input.intrinsics = frame.frame.intrinsics;
    input.T_W_C = scene.SiteInWorld(sim::mjcf_names::kStereoLeft);
    input.vehicle_p_W = input.T_W_C.translation();
    input.footprint_radius = footprint;
    paper.Process(input);
    px4.Process(input);
    // the true camera pose: what the view covered on ground truth, whatever the depth made of it
    const MarkResult mark =
        seen.Mark(input.intrinsics, input.T_W_C, options.rig.d_min, options.rig.d_max);
    if (mark.status != ScoringStatus::kOk) throw std::runtime_error("survey: " + mark.message);
    ++result.frames;
  }
  const std::vector<perception::LandingSite> paper_sites = paper.site_map().Cluster().sites;
  const std::vector<perception::LandingSite> px4_sites = px4.site_map().Cluster().sites;
  result.paper = ScoreDetection(paper_sites, grid, seen, footprint);
  result.px4 = ScoreDetection(px4_sites, grid, seen, footprint);
  result.paper_sites = static_cast<int>(paper_sites.size());
  result.px4_sites = static_cast<int>(px4_sites.size());
  result.seen_fraction = static_cast<double>(seen.SeenCells()) / grid.safe.total();
  result.seen_safe_fraction =
      result.paper.seen_cells > 0
          ? static_cast<double>(result.paper.seen_safe_cells) / result.paper.seen_cells
          : 0.0;
  return result;
}

}  // namespace lander::scoring
