#include "tests/support/survey.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "app/fly/demo_pilot.h"
#include "sim/vehicle_mjcf.h"
#include "worlds/world_spec.h"

namespace lander::test_support {

worlds::World GenerateSurveyWorld(const SurveyWorldSpec& spec) {
  worlds::WorldSpec world = worlds::Preset(spec.preset);
  // the survey tests were tuned with the preset's counts, whatever the size
  worlds::PinCounts(world);
  world.seed = spec.seed;
  if (spec.size > 0.0) world.size_x = world.size_y = spec.size;
  if (spec.ground_cell > 0.0) world.ground_cell = spec.ground_cell;
  return worlds::Generate(world);
}

void RenderPosedSurvey(render::TestScene& scene,
                       const std::vector<Eigen::Vector3d>& left_camera_positions,
                       const PosedSurveyOptions& options, const FrameVisitor& visit) {
  render::StereoRig rig(scene.model.get(), scene.camera, options.rig, options.rig_seed);
  for (size_t k = 0; k < left_camera_positions.size(); ++k) {
    scene.PlaceLeftCamera(left_camera_positions[k], 0.0);
    const double t = options.frame_period * static_cast<int>(k);
    const render::StereoRenderResult rendered = rig.Render(scene.data.get(), t);
    visit({rendered, scene.SiteInWorld(sim::mjcf_names::kStereoLeft), t});
  }
}

FlownSurvey FlySurvey(const sim::WorldMjcf& world, const std::vector<Eigen::Vector3d>& route,
                      const FlownSurveyOptions& options, const StepVisitor& step,
                      const FrameVisitor& visit) {
  sim::SimOptions sim_options;
  sim_options.seed = options.sim_seed;
  sim::Simulator sim(sim_options, world);
  render::StereoRig rig(sim.model(), sim_options.camera, options.rig, options.sim_seed);

  FlownSurvey flight;
  flight.T_B_C = rig.T_B_C();
  const double mass = sim_options.vehicle.mass;
  const double yaw = sim_options.start.yaw;
  // take-off straight up, hover, then the survey at its own (slower) speed
  fly::DemoPilotOptions climb_options;
  climb_options.cruise_speed = options.climb_speed;
  fly::DemoPilotOptions survey_options;
  survey_options.cruise_speed = options.survey_speed;
  const Eigen::Vector3d hover_W(0.0, 0.0, options.altitude);
  std::unique_ptr<fly::DemoPilot> pilot;
  bool surveying = false;
  double hover_reached = -1.0;

  const double dt_setpoint = 1.0 / sim_options.setpoint_rate;
  while (sim.status() == sim::SimStatus::kOk) {
    const sim::StepEvents events = sim.Step();
    const sim::VehicleTruth& truth = sim.truth();
    if (surveying && truth.t >= flight.survey_end) break;
    step(events, truth);
    if (events.camera_due) {
      const render::StereoRenderResult rendered = rig.Render(sim.mutable_data(), truth.t);
      ++flight.frames;
      // progress of the long render, for whoever watches the test
      if (flight.frames % 500 == 0)
        std::fprintf(stderr, "  t %.0f s: %d frames\n", truth.t, flight.frames);
      if (!rendered.status.ok()) ++flight.render_failures;
      Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
      T_W_B.linear() = truth.q_W_B.toRotationMatrix();
      T_W_B.translation() = truth.p_W;
      visit({rendered, T_W_B * rig.T_B_C(), truth.t});
    }
    if (events.setpoint_due && truth.t >= options.rest_time) {
      if (!pilot) {
        pilot = std::make_unique<fly::DemoPilot>(climb_options, mass,
                                                 std::vector<Eigen::Vector3d>{hover_W}, yaw);
      }
      if (!surveying && hover_reached < 0.0 && !std::isnan(pilot->reached_at()[0]))
        hover_reached = truth.t;
      if (!surveying && hover_reached >= 0.0 && truth.t >= hover_reached + options.hover_time) {
        pilot = std::make_unique<fly::DemoPilot>(survey_options, mass, route, yaw);
        surveying = true;
        flight.survey_start = truth.t;
        flight.survey_end = truth.t + options.survey_duration;
      }
      sim.SetSetpoint(pilot->Update(dt_setpoint, truth));
    }
  }
  if (sim.status() != sim::SimStatus::kOk) throw std::runtime_error("survey: simulation diverged");
  flight.crashed = sim.contacts().ever_crash_contact;
  return flight;
}

}  // namespace lander::test_support
