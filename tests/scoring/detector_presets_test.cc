// both landing-site detectors over rendered ground-truth depth, scored against the world's
// ground truth: an analytic world first, then the three presets, whose table this prints.
// reproduce: ctest -R DetectorPresets -V (label perception)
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
  DetectionScore paper;  // the paper's detector, options.preset
  DetectionScore px4;    // the PX4 safe landing planner baseline, same preset otherwise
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
        const MarkResult mark =
            seen.Mark(input.intrinsics, input.T_W_C, options.rig.d_min, options.rig.d_max);
        if (mark.status != ScoringStatus::kOk) throw std::runtime_error("survey: " + mark.message);
        ++result.frames;
      });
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

void Print(const std::string& world, const SurveyResult& r) {
  const auto row = [&](const char* detector, const DetectionScore& s) {
    const perception::SiteEvaluation& e = s.evaluation;
    std::printf(
        "  | %-15s | %-5s | %9.3f | %6.3f | %3d sites, %3d safe | %3d of %3d "
        "regions | seen %4.0f m^2, %4.1f%% safe |\n",
        world.c_str(), detector, s.precision, s.recall, e.sites, e.safe_sites, e.regions_with_site,
        e.safe_regions, s.seen_cells * s.cell_area,
        100.0 * s.seen_safe_cells / std::max(1, s.seen_cells));
  };
  row("paper", r.paper);
  row("px4", r.px4);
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
  const SurveyResult r = Survey(OneFlatSlabAmongSteepOnes(),
                                Eigen::AlignedBox2d(Eigen::Vector2d(-9, -7), Eigen::Vector2d(9, 8)),
                                {Eigen::Vector3d(0.0, 0.0, 10.0)});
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
  std::printf("  | world           | det.  | precision | recall | sites | regions | seen |\n");
  std::map<std::string, SurveyResult> results;
  for (const char* name : {"collapsed_block", "rubble_field", "flat_control"}) {
    const worlds::World world = test_support::GenerateSurveyWorld({name, 1});
    // 15 frames from 10 m, heading east; each sees 11.5 m along x and 15.4 m along y (the
    // image's long side lies along the body's y), so frames 9 m and lanes 12 m apart overlap by
    // more than a footprint: the seen ground stays connected where nothing hides it
    const SurveyResult r = Survey(
        world.mjcf, Eigen::AlignedBox2d(Eigen::Vector2d(-26, -21), Eigen::Vector2d(26, 21)),
        LawnMowerFrames(Eigen::AlignedBox2d(Eigen::Vector2d(-18, -12), Eigen::Vector2d(18, 12)),
                        9.0, 12.0, 10.0));
    Print(name, r);
    ASSERT_EQ(r.paper.status, ScoringStatus::kOk) << r.paper.message;
    ASSERT_EQ(r.px4.status, ScoringStatus::kOk) << r.px4.message;
    EXPECT_EQ(r.frames, 15);
    EXPECT_GT(r.seen_fraction, 0.7) << name;  // 47.6 x 39.4 m of the 52 x 42 m grid, less shade
    for (const DetectionScore* s : {&r.paper, &r.px4}) {
      // every preset has open safe ground, and each detector finds some of it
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
  std::printf("  | world           | det.  | precision | recall | sites | regions | seen |\n");
  for (const auto& [mode, preset] : {std::pair{render::DepthMode::kGroundTruthNoise, "sim"},
                                     std::pair{render::DepthMode::kStereo, "real"}}) {
    for (const char* name : {"collapsed_block", "rubble_field"}) {
      const worlds::World world = test_support::GenerateSurveyWorld({name, 1});
      SurveyOptions options;
      options.rig.depth_mode = mode;
      options.preset = preset;
      const SurveyResult r = Survey(
          world.mjcf, Eigen::AlignedBox2d(Eigen::Vector2d(-26, -21), Eigen::Vector2d(26, 21)),
          LawnMowerFrames(Eigen::AlignedBox2d(Eigen::Vector2d(-18, -12), Eigen::Vector2d(18, 12)),
                          9.0, 12.0, 10.0),
          options);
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
