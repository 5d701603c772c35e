// a closed-loop smoke test of the on-board stack in the simulator: ground-truth depth over the
// flat_control world, a short survey, the planned signal, the landing. the vehicle is flown by
// Onboard alone, on its own estimate; ground truth is read here only to score the landing.
// (the real episode runner is sim/run; this keeps to the least that proves the loop closes.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "autonomy/onboard/onboard.h"
#include "autonomy/perception/stage_timer.h"
#include "render/stereo_rig.h"
#include "sim/simulator.h"
#include "worlds/generator.h"
#include "worlds/world_spec.h"

namespace lander::onboard {
namespace {

TEST(OnboardSim, SurveysThenLandsOnItsFeetAtTheSiteNearestTheOperatorsPoint) {
  worlds::WorldSpec spec = worlds::Preset("flat_control");
  spec.seed = 3;
  const worlds::World world = worlds::Generate(spec);

  sim::SimOptions sim_options;
  sim_options.seed = 7;
  // a small, slow camera keeps the test short; the detector and mapping see it all the same
  sim_options.camera.width = 320;
  sim_options.camera.height = 240;
  sim_options.camera.rate = 5.0;
  sim::Simulator sim(sim_options, world.mjcf);
  render::StereoRig rig(sim.model(), sim_options.camera, render::StereoRigOptions{},
                        sim_options.seed);

  OnboardOptions options;
  options.control.mass = sim_options.vehicle.mass;
  options.control.landing.gear_height = sim_options.vehicle.gear_height;
  options.mission.takeoff_altitude = 3.0;
  options.mission.survey_min_W = Eigen::Vector2d(0.0, 0.0);
  options.mission.survey_max_W = Eigen::Vector2d(4.0, 0.0);  // one 4 m lane
  options.mission.survey_altitude = 7.0;
  // a detector slower than the camera (5 Hz here) takes every third frame and drops the two
  // that come while it works: with every frame due (rate 0), 0.45 s busy per frame taken
  options.rates.detection_rate = 0.0;
  options.latency.detector = 0.45;
  // the vehicle is told nothing of where it stands: it aligns on its own sensors
  Onboard onboard(options);

  const Eigen::Vector3d point_W(3.0, 1.0, 0.0);
  const double command_time = 16.0;  // s, during the survey lane
  bool commanded = false;
  std::vector<perception::LandingSite> sites_at_command;
  double landed_at = NAN;
  double render_ms = 0.0, stereo_ms = 0.0, update_ms = 0.0;  // cpu, reported only
  while (sim.status() == sim::SimStatus::kOk && sim.time() < 90.0) {
    const sim::StepEvents events = sim.Step();
    if (events.imu) onboard.OnImu(*events.imu);
    if (events.baro) onboard.OnBaro(*events.baro);
    if (events.gps) onboard.OnGps(*events.gps);
    if (events.mag) onboard.OnMag(*events.mag);
    if (events.battery) onboard.OnBattery(*events.battery);
    if (events.link) onboard.OnLink(*events.link);
    if (!commanded && sim.truth().t >= command_time) {
      onboard.OnOperator({sim.truth().t, mission::OperatorCommand::kLandNearPoint, 0, point_W});
      sites_at_command = onboard.telemetry().sites;
      commanded = true;
    }
    if (events.camera_due) {
      perception::Stopwatch watch;
      render::StereoRenderResult frame = rig.Render(sim.mutable_data(), sim.truth().t);
      ASSERT_TRUE(frame.status.ok());
      render_ms += watch.Lap().cpu_ms;
      onboard.OnStereo(frame.frame);
      stereo_ms += watch.Lap().cpu_ms;
    }
    if (events.setpoint_due) {
      perception::Stopwatch watch;
      sim.SetSetpoint(onboard.Update(sim.truth().t));
      update_ms += watch.Lap().cpu_ms;
    }
    if (std::isnan(landed_at) && onboard.telemetry().state == mission::MissionState::kLanded) {
      landed_at = sim.time();
    }
    if (sim.time() > landed_at + 2.0) break;  // settle on the feet
  }
  for (const mission::DecisionLogEntry& e : onboard.decisions()) {
    std::cout << e.t << " " << mission::ToString(e.from) << " -> " << mission::ToString(e.to)
              << ": " << e.reason << "\n";
  }
  const Telemetry& telemetry = onboard.telemetry();
  ASSERT_EQ(sim.status(), sim::SimStatus::kOk);
  ASSERT_EQ(telemetry.state, mission::MissionState::kLanded);
  EXPECT_EQ(telemetry.trigger, mission::LandingTrigger::kPlanned);
  ASSERT_TRUE(telemetry.chosen_site_id.has_value());
  EXPECT_EQ(telemetry.setpoint.mode, msgs::AttitudeThrustSetpoint::Mode::kMotorsOff);

  // on its feet, nothing else touched. a rigid four-legged frame on ground that is safe but not
  // a perfect plane (roughness up to 5 cm) rests on three or four of them
  const sim::ContactReport& contacts = sim.contacts();
  EXPECT_GE(contacts.FeetInContact(), 3);
  const double tilt_deg =
      std::acos(std::clamp((sim.truth().q_W_B * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0)) * 180.0 /
      M_PI;
  EXPECT_LT(tilt_deg, 5.0);  // resting level on level ground
  EXPECT_FALSE(contacts.ever_crash_contact) << contacts.first_crash_part;
  EXPECT_FALSE(contacts.ever_leg_contact);
  // near the chosen site: the site and the flight share the estimate, so what is left is the
  // estimator's drift between seeing the site and touching down, and the landing's own error
  const double miss = (sim.truth().p_W.head<2>() - telemetry.chosen_site_W.head<2>()).norm();
  std::cout << "touchdown " << miss << " m from the chosen site " << *telemetry.chosen_site_id
            << "; " << telemetry.detector_calls << " detector calls, median "
            << onboard.detector_timing().MedianWallMs() << " ms; " << telemetry.map_insertions
            << " map insertions; cpu s: render " << render_ms / 1e3 << ", OnStereo "
            << stereo_ms / 1e3 << ", Update " << update_ms / 1e3 << " over " << sim.time()
            << " s simulated\n";
  EXPECT_LT(miss, 1.0);

  // the site chosen is the listed one nearest the operator's point (the list may have grown
  // between the command and the choice, so compare with the list of the choice itself)
  const mission::DecisionLogEntry* choice = nullptr;
  for (const mission::DecisionLogEntry& e : onboard.decisions()) {
    if (e.to == mission::MissionState::kApproach) choice = &e;
  }
  ASSERT_NE(choice, nullptr);
  EXPECT_EQ(choice->site_id, *telemetry.chosen_site_id);
  EXPECT_NE(choice->reason.find("from the operator's point"), std::string::npos);

  // the artifacts: the frame that chose the site, a map, timings
  ASSERT_TRUE(onboard.choosing_frame().has_value());
  EXPECT_FALSE(onboard.choosing_frame()->depth.empty());
  EXPECT_FALSE(onboard.choosing_frame()->result.frame.layers.empty());
  // and it saw the chosen site: the site projects into its image
  const ChoosingFrame& chooser = *onboard.choosing_frame();
  const Eigen::Vector3d site_C = chooser.T_W_C.inverse() * telemetry.chosen_site_W;
  ASSERT_GT(site_C.z(), 0.0);
  const double u = chooser.intrinsics.fx * site_C.x() / site_C.z() + chooser.intrinsics.cx;
  const double v = chooser.intrinsics.fy * site_C.y() / site_C.z() + chooser.intrinsics.cy;
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, chooser.depth.cols);
  EXPECT_GE(v, 0.0);
  EXPECT_LT(v, chooser.depth.rows);
  EXPECT_GT(onboard.octree().size(), 0u);
  EXPECT_GT(telemetry.mesh_integrations, 0);
  EXPECT_EQ(onboard.mesh().frames(), telemetry.mesh_integrations);
  EXPECT_EQ(onboard.detector_timing().wall_ms.size(),
            static_cast<size_t>(telemetry.detector_calls));
  EXPECT_GT(telemetry.detector_calls, 5);
  // the frames dropped while the detector was busy: two for every one taken
  std::cout << "detector: " << telemetry.detector_frames_taken << " frames taken, "
            << telemetry.detector_frames_dropped << " dropped while busy\n";
  EXPECT_NEAR(telemetry.detector_frames_dropped, 2 * telemetry.detector_frames_taken, 2);
  EXPECT_LE(telemetry.detector_calls, telemetry.detector_frames_taken);
}

}  // namespace
}  // namespace lander::onboard
