// whole scenarios flown headless with the real on-board stack, scored on ground truth: the
// vehicle must land, on a site that is safe in ground truth, on terrain no steeper than 15 deg.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "app/run/episode.h"
#include "app/run/world_source.h"
#include "app/scenario/scenario.h"
#include "sim/mujoco_model.h"

namespace lander::run {
namespace {

// shortens the shipped scenarios for ctest: a smaller world around the same survey, a coarser
// ground grid and colour views without shadows (the rendering cost; see the README's Speed)
const std::vector<std::string> kShort = {
    "world.size_x=30",
    "world.size_y=30",
    "world.ground_cell=0.2",
    "depth.render.shadows=false",
    "depth.render.reflections=false",
    "depth.render.skybox=false",
};

void FlyAndExpectSafeLanding(const std::string& name, std::vector<std::string> sets) {
  sim::InstallMujocoHandlers();
  sets.insert(sets.begin(), kShort.begin(), kShort.end());
  const std::string file = std::string(LANDER_SCENARIOS_DIR) + "/" + name + ".yaml";
  const scenario::LoadResult loaded = scenario::LoadScenario(file, sets);
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics.front().ToString();
  Episode episode(*loaded.scenario, BuildWorld(loaded.scenario->world));
  episode.Run({});
  const LandingScore score = episode.Score();
  const EpisodeStats& stats = episode.stats();
  std::printf(
      "  %s: %s (%s), trigger %s at %.1f s, touchdown at %.1f s, slope %.2f deg, tilt %.2f deg, "
      "impact %.2f m/s, %.2f m from the site, rmse %.2f m, %.1f s simulated, rtf %.2f\n",
      name.c_str(), ToString(score.reason), score.detail.c_str(), mission::ToString(stats.trigger),
      stats.trigger_time, episode.observation().touchdown_time, score.slope_deg, score.tilt_deg,
      score.impact_speed_mps, score.touchdown_error_m, stats.estimation_rmse_m,
      episode.timing().sim_s, episode.timing().RealTimeFactor());
  EXPECT_TRUE(score.success) << ToString(score.reason) << ": " << score.detail;
  EXPECT_LE(score.slope_deg, 15.0);
  EXPECT_TRUE(score.site_gt_safe);
  EXPECT_TRUE(score.touchdown_gt_safe);
}

TEST(ScenarioFlight, CollapsedBlockPlannedLanding) {
  FlyAndExpectSafeLanding("collapsed_block_sim", {"mission.trigger.time=30"});
}

// the realistic default: stereo depth with image noise, latencies, a start from GPS and compass,
// 2 m/s of wind with gusts (one fixed seed: the statistics are lander mc's)
TEST(ScenarioFlight, CollapsedBlockRealStereoLanding) {
  FlyAndExpectSafeLanding(
      "collapsed_block_real",
      {"mission.trigger.time=30", "sensors.mag.heading_error_deg=-3", "wind.direction_deg=120"});
}

TEST(ScenarioFlight, LowBatteryLandsAtTheCheapestSite) {
  FlyAndExpectSafeLanding("low_battery", {});
}

TEST(ScenarioFlight, CommsLossLandsNearTheStation) { FlyAndExpectSafeLanding("comms_loss", {}); }

}  // namespace
}  // namespace lander::run
