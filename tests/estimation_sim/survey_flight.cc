#include "tests/estimation_sim/survey_flight.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "app/fly/demo_pilot.h"
#include "render/stereo_rig.h"
#include "sim/simulator.h"
#include "sim/vehicle_mjcf.h"
#include "worlds/generator.h"
#include "worlds/world_spec.h"

namespace lander::estimation::testing {
namespace {

// the lawn-mower legs at altitude, starting above the launch point: along +x, over by one
// spacing, back along -x, and so on; more legs than the survey time needs
std::vector<Eigen::Vector3d> LawnMower(const SurveyOptions& o) {
  std::vector<Eigen::Vector3d> route;
  const double half = 0.5 * o.leg_length;
  double y = -2.0 * o.leg_spacing;
  route.emplace_back(0.0, y, o.altitude);
  for (int leg = 0; leg < 12; ++leg, y += o.leg_spacing) {
    const double x = leg % 2 == 0 ? half : -half;
    route.emplace_back(x, y, o.altitude);
    route.emplace_back(x, y + o.leg_spacing, o.altitude);
  }
  return route;
}

}  // namespace

SurveyFlight FlySurvey(const SurveyOptions& options) {
  worlds::WorldSpec spec = worlds::Preset(options.preset);
  spec.seed = options.world_seed;
  spec.size_x = spec.size_y = options.world_size;
  spec.ground_cell = options.ground_cell;
  const worlds::World world = worlds::Generate(spec);

  sim::SimOptions sim_options;
  sim_options.seed = options.sim_seed;
  sim::Simulator sim(sim_options, world.mjcf);
  // ground-truth depth; the right view only when the vo searches it
  render::StereoRigOptions rig_options;
  rig_options.right_view = options.vo.point_source == VoPointSource::kRowSearch;
  render::StereoRig rig(sim.model(), sim_options.camera, rig_options, options.sim_seed);
  StereoVo vo(options.vo);

  SurveyFlight flight;
  flight.T_B_C = rig.T_B_C();
  const double mass = sim_options.vehicle.mass;
  const double yaw = sim_options.start.yaw;
  // take-off straight up, hover, then the survey at its own (slower) speed
  fly::DemoPilotOptions climb_options;
  climb_options.cruise_speed = options.climb_speed;
  fly::DemoPilotOptions survey_options;
  survey_options.cruise_speed = options.survey_speed;
  const Eigen::Vector3d hover_W(0.0, 0.0, options.altitude);
  const std::vector<Eigen::Vector3d> route = LawnMower(options);
  std::unique_ptr<fly::DemoPilot> pilot;
  bool surveying = false;
  double hover_reached = -1.0;

  const auto record = [&](SurveyEvent::Kind kind, double t) -> SurveyEvent& {
    SurveyEvent& e = flight.events.emplace_back();
    e.kind = kind;
    e.t = t;
    e.true_p_W = sim.truth().p_W;
    return e;
  };
  const double dt_setpoint = 1.0 / sim_options.setpoint_rate;
  while (sim.status() == sim::SimStatus::kOk) {
    const sim::StepEvents events = sim.Step();
    const sim::VehicleTruth& truth = sim.truth();
    if (surveying && truth.t >= flight.survey_end) break;
    if (events.imu) record(SurveyEvent::Kind::kImu, truth.t).imu = *events.imu;
    if (events.baro) record(SurveyEvent::Kind::kBaro, truth.t).baro = *events.baro;
    if (events.gps) record(SurveyEvent::Kind::kGps, truth.t).gps = *events.gps;
    if (events.camera_due) {
      const render::StereoRenderResult rendered = rig.Render(sim.mutable_data(), truth.t);
      const bool ok = rendered.status.ok();
      ++flight.frames;
      // progress of the long render, for whoever watches the test
      if (flight.frames % 500 == 0)
        std::fprintf(stderr, "  t %.0f s: %d frames\n", truth.t, flight.frames);
      if (!ok) {
        ++flight.render_failures;
      } else {
        SurveyEvent& e = record(SurveyEvent::Kind::kVo, truth.t);
        e.vo = vo.Track(rendered.frame);
        Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
        T_W_B.linear() = truth.q_W_B.toRotationMatrix();
        T_W_B.translation() = truth.p_W;
        e.true_T_W_C = T_W_B * rig.T_B_C();
      }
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

}  // namespace lander::estimation::testing
