// both landing-site detectors over rendered ground-truth depth, scored against the world's
// ground truth: an analytic world first, then the presets, whose table this prints, each site
// list twice: the paper's single-frame list (every detected site offered at once: "1 view") and
// the evidence over frames (a site offered after min_views safe views, withdrawn by an unsafe
// one: "3 views", the default). reproduce: ctest -R DetectorPresets -V (label perception)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/scoring/detection_score.h"
#include "app/scoring/safety_grid.h"
#include "app/scoring/seen_mask.h"
#include "autonomy/perception/site_pipeline.h"
#include "tests/render/test_scene.h"
#include "tests/support/lawn_mower.h"
#include "tests/support/survey.h"
#include "worlds/ground_truth.h"

namespace lander::scoring {
namespace {

using test_support::LawnMowerFrames;

// what the detectors see: the rig's depth mode (and its noise or matcher) and the paper's preset
struct SurveyOptions {
  render::StereoRigOptions rig;  // gt by default
  std::string preset = "sim";    // perception::Preset name, for both detectors
};

struct SurveyResult {
  DetectionScore paper;  // the paper's detector, options.preset, evidence over frames
  DetectionScore px4;    // the PX4 safe landing planner baseline, same preset otherwise
  DetectionScore paper_single, px4_single;  // the same with the single-frame list
  int min_views = 0;                        // of the evidence
  int frames = 0;
  int paper_sites = 0, px4_sites = 0;
  double seen_fraction = 0.0;       // of the truth grid's cells
  double seen_safe_fraction = 0.0;  // of the seen cells, the safe ones
};

// the ground truth over truth_area, the vehicle's stereo rig (options.rig's depth) at each
// position (level, heading east), both detectors through SitePipeline; footprint: the ground
// truth's. the seen mask is what the view covered on ground truth from the true pose, whatever
// the rig's depth made of it, so the detectors are scored on the same ground
SurveyResult Survey(const sim::WorldMjcf& world, const Eigen::AlignedBox2d& truth_area,
                    const std::vector<Eigen::Vector3d>& left_camera_positions,
                    const SurveyOptions& options = {}) {
  const worlds::GroundTruth truth =
      worlds::GroundTruth::FromWorld(world, truth_area, worlds::GroundTruthOptions{});
  const perception::SafetyGrid grid = SafetyGridFromTruth(truth);
  const double footprint = truth.options().safety.footprint_radius;

  const std::optional<perception::PerceptionOptions> preset = perception::Preset(options.preset);
  if (!preset) throw std::invalid_argument("survey: no preset " + options.preset);
  perception::PerceptionOptions paper_options = *preset;
  perception::PerceptionOptions px4_options = paper_options;
  px4_options.detector = perception::DetectorKind::kPx4;
  perception::SitePipeline paper(paper_options), px4(px4_options);
  // the paper's list: every site of every frame, never withdrawn
  perception::PerceptionOptions paper_single_options = paper_options,
                                px4_single_options = px4_options;
  for (perception::PerceptionOptions* o : {&paper_single_options, &px4_single_options}) {
    o->sites.min_views = 1;
    o->sites.withdraw_unsafe = false;
  }
  perception::SitePipeline paper_single(paper_single_options), px4_single(px4_single_options);
  SeenMask seen(grid, HeightGridFromTruth(truth));

  SurveyResult result;
  render::TestScene scene = render::MakeScene(world);
  test_support::PosedSurveyOptions posed;
  posed.rig = options.rig;
  posed.frame_period = 0.05;
  test_support::RenderPosedSurvey(
      scene, left_camera_positions, posed, [&](const test_support::SurveyFrame& frame) {
        if (!frame.rendered.status.ok()) throw std::runtime_error("survey: a frame did not render");
        perception::FrameInput input;
        input.depth = frame.rendered.frame.depth;
        input.intrinsics = frame.rendered.frame.intrinsics;
        input.T_W_C = frame.T_W_C;
        input.vehicle_p_W = input.T_W_C.translation();
        input.footprint_radius = footprint;
        paper.Process(input);
        px4.Process(input);
        paper_single.Process(input);
        px4_single.Process(input);
        const MarkResult mark =
            seen.Mark(input.intrinsics, input.T_W_C, options.rig.d_min, options.rig.d_max);
        if (mark.status != ScoringStatus::kOk) throw std::runtime_error("survey: " + mark.message);
        ++result.frames;
      });
  const std::vector<perception::LandingSite> paper_sites = paper.site_map().Cluster().sites;
  const std::vector<perception::LandingSite> px4_sites = px4.site_map().Cluster().sites;
  result.paper = ScoreDetection(paper_sites, grid, seen, footprint);
  result.px4 = ScoreDetection(px4_sites, grid, seen, footprint);
  result.paper_single =
      ScoreDetection(paper_single.site_map().Cluster().sites, grid, seen, footprint);
  result.px4_single = ScoreDetection(px4_single.site_map().Cluster().sites, grid, seen, footprint);
  result.min_views = paper_options.sites.min_views;
  result.paper_sites = static_cast<int>(paper_sites.size());
  result.px4_sites = static_cast<int>(px4_sites.size());
  result.seen_fraction = static_cast<double>(seen.SeenCells()) / grid.safe.total();
  result.seen_safe_fraction =
      result.paper.seen_cells > 0
          ? static_cast<double>(result.paper.seen_safe_cells) / result.paper.seen_cells
          : 0.0;
  return result;
}

constexpr char kHeader[] =
    "  | world           | det.  | views | precision | recall | sites | regions | seen |\n";

void Print(const std::string& world, const SurveyResult& r) {
  const auto row = [&](const char* detector, int views, const DetectionScore& s) {
    const perception::SiteEvaluation& e = s.evaluation;
    std::printf(
        "  | %-15s | %-5s | %5d | %9.3f | %6.3f | %3d sites, %3d safe | %3d of %3d "
        "regions | seen %4.0f m^2, %4.1f%% safe |\n",
        world.c_str(), detector, views, s.precision, s.recall, e.sites, e.safe_sites,
        e.regions_with_site, e.safe_regions, s.seen_cells * s.cell_area,
        100.0 * s.seen_safe_cells / std::max(1, s.seen_cells));
  };
  row("paper", 1, r.paper_single);
  row("paper", r.min_views, r.paper);
  row("px4", 1, r.px4_single);
  row("px4", r.min_views, r.px4);
}

// the survey of the presets: frames 3 m apart from 10 m, heading east, on lanes 12 m apart. each
// frame sees 11.5 m along x and 15.4 m along y (the image's long side lies along the body's y),
// so the seen ground stays connected where nothing hides it and each spot is in view of 3 to 4
// frames of a lane: the evidence over frames has views to weigh
std::vector<Eigen::Vector3d> PresetSurvey() {
  return LawnMowerFrames(Eigen::AlignedBox2d(Eigen::Vector2d(-18, -12), Eigen::Vector2d(18, 12)),
                         3.0, 12.0, 10.0);
}

// one level 4 x 4 m slab with 4 x 4 m slabs tilted 30 and 25 degrees beside it, nothing below
// (no ground: what the camera sees between them is no surface, unsafe in the truth and invalid
// in depth), seen from 10 m above the level one
sim::WorldMjcf OneFlatSlabAmongSteepOnes() {
  return render::Geoms(
      "    <geom name=\"level\" type=\"box\" pos=\"0 0 1\" size=\"2 2 0.125\"/>\n"
      "    <geom name=\"west\" type=\"box\" pos=\"-5 0 1\" euler=\"0 0.5236 0\" size=\"2 2 "
      "0.125\"/>\n"
      "    <geom name=\"east\" type=\"box\" pos=\"5 0 1\" euler=\"0 -0.5236 0\" size=\"2 2 "
      "0.125\"/>\n"
      "    <geom name=\"north\" type=\"box\" pos=\"0 5 1\" euler=\"0.4363 0 0\" size=\"2 2 "
      "0.125\"/>\n");
}

TEST(DetectorPresets, OnlyTheLevelSlabAmongSteepOnesHoldsSites) {
  // the same view three times: as many as the evidence asks for
  const Eigen::Vector3d above(0.0, 0.0, 10.0);
  const SurveyResult r = Survey(OneFlatSlabAmongSteepOnes(),
                                Eigen::AlignedBox2d(Eigen::Vector2d(-9, -7), Eigen::Vector2d(9, 8)),
                                {above, above, above});
  Print("one_level_slab", r);
  for (const DetectionScore* s : {&r.paper, &r.px4}) {
    ASSERT_EQ(s->status, ScoringStatus::kOk) << s->message;
    // the level top is the one safe region one footprint across
    EXPECT_EQ(s->evaluation.safe_regions, 1);
    EXPECT_GE(s->evaluation.sites, 1);
    EXPECT_DOUBLE_EQ(s->precision, 1.0);
    EXPECT_DOUBLE_EQ(s->recall, 1.0);
  }
}

TEST(DetectorPresets, PrecisionAndRecallOfBothDetectorsOnThePresets) {
  std::printf("%s", kHeader);
  std::map<std::string, SurveyResult> results;
  for (const char* name : {"collapsed_block", "rubble_field", "flat_control", "debris_pile"}) {
    const worlds::World world = test_support::GenerateSurveyWorld({name, 1});
    const SurveyResult r =
        Survey(world.mjcf, Eigen::AlignedBox2d(Eigen::Vector2d(-26, -21), Eigen::Vector2d(26, 21)),
               PresetSurvey());
    Print(name, r);
    ASSERT_EQ(r.paper.status, ScoringStatus::kOk) << r.paper.message;
    ASSERT_EQ(r.px4.status, ScoringStatus::kOk) << r.px4.message;
    EXPECT_EQ(r.frames, static_cast<int>(PresetSurvey().size()));
    EXPECT_GT(r.seen_fraction, 0.7) << name;  // 47.6 x 39.4 m of the 52 x 42 m grid, less shade
    // every preset has open safe ground, and each detector finds some of it in single frames.
    // over frames only the paper's: the PX4 planner judges only the patches within 3.5 m of the
    // vehicle (a 10 m grid less the 1.5 m patch radius) and its cells need a few frames of
    // hysteresis, so with frames 3 m apart a spot never gets min_views views; in flight (frames
    // 0.25 m apart at 2 Hz and 0.5 m/s) it gets dozens
    for (const DetectionScore* s : {&r.paper_single, &r.px4_single, &r.paper}) {
      EXPECT_GE(s->evaluation.safe_regions, 1) << name;
      EXPECT_GE(s->evaluation.regions_with_site, 1) << name;
    }
    results[name] = r;
  }
  // the presets as specified: flat_control is mostly flat, rubble_field has few safe spots
  EXPECT_GT(results["flat_control"].seen_safe_fraction, 0.9);
  EXPECT_GT(results["flat_control"].seen_safe_fraction,
            results["collapsed_block"].seen_safe_fraction);
  EXPECT_GT(results["collapsed_block"].seen_safe_fraction,
            results["rubble_field"].seen_safe_fraction);
  // where > 90% of the seen ground is safe, sites dropped at random would be safe ~90% of the
  // time; a detector must do at least about as well (below 0.8 it would prefer unsafe spots)
  EXPECT_GE(results["flat_control"].paper.precision, 0.8);
  EXPECT_GE(results["flat_control"].px4.precision, 0.8);
}

// the same survey on the depth a real sensor gives: ground truth plus the axial noise model
// (gt_noise) with the "sim" preset, and semi-global matching of the rendered pair (stereo) with
// the "real" preset, as in the shipped scenarios rubble_field and collapsed_block_stereo
TEST(DetectorPresets, PrecisionAndRecallOnNoisyDepth) {
  std::printf("%s", kHeader);
  for (const auto& [mode, preset] : {std::pair{render::DepthMode::kGroundTruthNoise, "sim"},
                                     std::pair{render::DepthMode::kStereo, "real"}}) {
    for (const char* name : {"collapsed_block", "rubble_field", "debris_pile"}) {
      const worlds::World world = test_support::GenerateSurveyWorld({name, 1});
      SurveyOptions options;
      options.rig.depth_mode = mode;
      options.preset = preset;
      const SurveyResult r = Survey(
          world.mjcf, Eigen::AlignedBox2d(Eigen::Vector2d(-26, -21), Eigen::Vector2d(26, 21)),
          PresetSurvey(), options);
      const std::string label = std::string(name) + "/" + std::string(render::DepthModeName(mode));
      Print(label, r);
      ASSERT_EQ(r.paper.status, ScoringStatus::kOk) << r.paper.message;
      // the paper's detector finds some of the open safe ground through the noise, and its
      // sites beat dropping them at random on the seen ground
      EXPECT_GE(r.paper.evaluation.regions_with_site, 1) << label;
      EXPECT_GT(r.paper.precision, r.seen_safe_fraction) << label;
    }
  }
}

}  // namespace
}  // namespace lander::scoring
