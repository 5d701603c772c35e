#include "app/run/episode.h"

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "app/run/grader.h"
#include "app/scoring/safety_grid.h"
#include "sim/rate_scheduler.h"

namespace lander::run {
namespace {

using Clock = std::chrono::steady_clock;
using mission::LandingTrigger;
using mission::MissionState;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// s of cpu time of the whole process (every thread: the renderer rasterises on several)
double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// adds the wall and cpu time of one call of fn to its stage
template <typename Fn>
void Timed(EpisodeTiming& timing, const char* stage, Fn&& fn) {
  const Clock::time_point start = Clock::now();
  const double cpu = ProcessCpuSeconds();
  fn();
  timing.stages_s[stage] += Seconds(start);
  timing.stages_cpu_s[stage] += ProcessCpuSeconds() - cpu;
}

// the mission is on its way down: a landing signal is in force, or it is returning to land
bool LandingBegun(const onboard::Telemetry& telemetry) {
  switch (telemetry.state) {
    case MissionState::kSelectSite:
    case MissionState::kApproach:
    case MissionState::kLanding:
    case MissionState::kLanded:
    case MissionState::kReturnToLaunch:
      return true;
    default:
      return telemetry.trigger != LandingTrigger::kNone;
  }
}

// the mission flies back to the launch point, or lands there after doing so (no site chosen)
bool ReturningToLaunch(const onboard::Telemetry& telemetry) {
  return !telemetry.chosen_site_id && telemetry.chosen_site_W.allFinite() &&
         (telemetry.state == MissionState::kReturnToLaunch ||
          telemetry.state == MissionState::kLanding || telemetry.state == MissionState::kLanded);
}

// what the operator sends: a site id, a point, or for a designated structure its centre and
// radius only (the footprint stays in ground truth)
mission::OperatorCommand PlannedCommand(const scenario::PlannedTrigger& planned) {
  mission::OperatorCommand command;
  command.t = planned.time_s;
  if (planned.target) {
    command.kind = mission::OperatorCommand::kLandOnStructure;
    command.point_W = Eigen::Vector3d(planned.target->centre_W.x(), planned.target->centre_W.y(),
                                      planned.target->ground_z);
    command.radius = planned.target->radius;
  } else if (planned.site_id) {
    command.kind = mission::OperatorCommand::kLandAtSite;
    command.site_id = *planned.site_id;
  } else {
    command.kind = mission::OperatorCommand::kLandNearPoint;
    command.point_W = planned.point_W;
  }
  return command;
}

}  // namespace

Episode::Episode(const scenario::Scenario& scenario, worlds::World world)
    : scenario_(scenario), world_(std::move(world)) {
  const Clock::time_point start = Clock::now();
  sim_ = std::make_unique<sim::Simulator>(scenario_.sim, world_.mjcf);
  // the static geoms of the compiled model are the world; the vehicle moves and is left out
  ground_truth_ = std::make_unique<worlds::GroundTruth>(
      worlds::GroundTruth::FromModel(sim_->model(), world_.area, GraderTruthOptions(scenario_)));
  ground_truth_->SetStructures(world_.structures);
  monitor_ =
      std::make_unique<LandingMonitor>(scenario_.success, scenario_.sim.vehicle, *ground_truth_);
  rig_ = std::make_unique<render::StereoRig>(sim_->model(), scenario_.sim.camera, scenario_.depth,
                                             scenario_.sim.seed);
  // the vehicle is told nothing of where it was put: it aligns from its own sensors
  onboard_ = std::make_unique<onboard::Onboard>(scenario_.onboard);
  safety_grid_ = scoring::SafetyGridFromTruth(*ground_truth_);
  seen_ = std::make_unique<scoring::SeenMask>(safety_grid_,
                                              scoring::HeightGridFromTruth(*ground_truth_));
  timing_.setup_s = Seconds(start);
}

Episode::~Episode() = default;

scoring::DetectionScore Episode::Detection() const {
  return scoring::ScoreDetection(onboard_->telemetry().sites, safety_grid_, *seen_,
                                 ground_truth_->options().safety.footprint_radius);
}

LandingScore Episode::Score() const {
  std::optional<int> target;
  if (scenario_.planned && scenario_.planned->target)
    target = scenario_.planned->target->structure_id;
  return ScoreLanding(monitor_->observation(), *ground_truth_, scenario_.success, target);
}

void Episode::StrikeDebugFault() const {
  using Kind = scenario::DebugFault::Kind;
  const scenario::DebugFault& fault = scenario_.debug;
  if (fault.kind == Kind::kNone || !fault.AppliesTo(scenario_.seed)) return;
  if (sim_->time() < fault.at_s) return;
  if (fault.kind == Kind::kCrash) std::abort();  // test-only: a child that dies on a signal
  for (;;) std::this_thread::sleep_for(std::chrono::hours(1));  // test-only: a child that hangs
}

void Episode::RecordAlignment() {
  if (!std::isnan(stats_.aligned_at_s) || !onboard_->estimator().health().aligned) return;
  const msgs::StateEstimate estimate = onboard_->estimator().Estimate();
  const sim::VehicleTruth& truth = sim_->truth();
  const auto yaw = [](const Eigen::Quaterniond& q) {
    const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
    return std::atan2(x.y(), x.x());
  };
  stats_.aligned_at_s = estimate.t;
  stats_.initial_error_m = (estimate.p_W - truth.p_W).norm();
  stats_.initial_yaw_error_deg =
      std::remainder(yaw(estimate.q_W_B) - yaw(truth.q_W_B), 2.0 * M_PI) * 180.0 / M_PI;
}

void Episode::Watch() {
  const onboard::Telemetry& telemetry = onboard_->telemetry();
  const sim::VehicleTruth& truth = sim_->truth();
  if (stats_.trigger == LandingTrigger::kNone && telemetry.trigger != LandingTrigger::kNone) {
    stats_.trigger = telemetry.trigger;
    stats_.trigger_time = telemetry.t;
  }
  // a chosen site, or after a return to launch the launch point itself (the true one: that is
  // where the vehicle was told to come back to)
  LandingTarget target;
  if (telemetry.chosen_site_id) {
    target = {TargetKind::kSite, telemetry.chosen_site_W};
  } else if (ReturningToLaunch(telemetry)) {
    target = {TargetKind::kLaunch, scenario_.sim.start.p_W};
  }
  // the setpoint the autopilot holds (the last one sent reaches it latency.mpc later)
  const bool motors_off =
      sim_->active_setpoint().mode == msgs::AttitudeThrustSetpoint::Mode::kMotorsOff;
  monitor_->Update(truth, sim_->contacts(), LandingBegun(telemetry), motors_off, target,
                   {sim_->status() == sim::SimStatus::kDiverged, sim_->contacts_dropped()});
}

void Episode::Run(const std::function<void(const Progress&)>& progress, double progress_period) {
  const Clock::time_point start = Clock::now();
  const scenario::SuccessCriteria& criteria = scenario_.success;
  const double rate = sim_->options().physics_rate;
  sim::RateScheduler clock(rate);
  const int telemetry_event = clock.Add(scenario_.outputs.telemetry_rate);
  const int progress_event = clock.Add(1.0 / progress_period);
  std::optional<mission::OperatorCommand> command;
  if (scenario_.trigger == scenario::TriggerKind::kPlanned && scenario_.planned) {
    command = PlannedCommand(*scenario_.planned);
  }
  const double initial_charge = sim_->battery().state_of_charge;
  const double cpu_start = ProcessCpuSeconds();

  for (int64_t k = 0;; ++k) {
    sim::StepEvents events;
    Timed(timing_, "physics", [&] { events = sim_->Step(); });
    const double t = sim_->truth().t;
    StrikeDebugFault();

    Timed(timing_, "onboard_sensors", [&] {
      if (events.imu) onboard_->OnImu(*events.imu);
      if (events.baro) onboard_->OnBaro(*events.baro);
      if (events.gps) onboard_->OnGps(*events.gps);
      if (events.mag) onboard_->OnMag(*events.mag);
      if (events.battery) onboard_->OnBattery(*events.battery);
      if (events.link) onboard_->OnLink(*events.link);
      if (command && !stats_.operator_command_sent && t >= command->t) {
        onboard_->OnOperator(*command);
        stats_.operator_command_sent = true;
      }
    });
    RecordAlignment();
    if (events.camera_due) {
      render::StereoRenderResult frame;
      Timed(timing_, "render", [&] { frame = rig_->Render(sim_->mutable_data(), t); });
      if (!frame.status.ok()) {
        throw std::runtime_error("rendering the stereo frame at t = " + std::to_string(t) +
                                 " s: " + frame.status.message);
      }
      ++stats_.frames_rendered;
      const int detector_frames = onboard_->telemetry().detector_frames_taken;
      Timed(timing_, "onboard_stereo", [&] { onboard_->OnStereo(frame.frame); });
      if (onboard_->telemetry().detector_frames_taken != detector_frames) {
        // what the camera's view covered at the detector's frame, by the true camera pose and
        // the depth range on ground truth: recall counts those cells
        Timed(timing_, "watch", [&] {
          const sim::VehicleTruth& truth = sim_->truth();
          Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
          T_W_B.linear() = truth.q_W_B.toRotationMatrix();
          T_W_B.translation() = truth.p_W;
          seen_->Mark(frame.frame.intrinsics, T_W_B * frame.frame.T_B_C, scenario_.depth.d_min,
                      scenario_.depth.d_max);
        });
      }
    }
    if (events.setpoint_due) {
      Timed(timing_, "onboard_update", [&] { sim_->SetSetpoint(onboard_->Update(t)); });
      const onboard::Telemetry& telemetry = onboard_->telemetry();
      if (telemetry.estimator_aligned && sim_->contacts().FeetInContact() == 0 &&
          !sim_->contacts().leg_contact) {
        squared_error_sum_ += (telemetry.estimate.p_W - sim_->truth().p_W).squaredNorm();
        ++stats_.estimation_samples;
      }
    }
    Timed(timing_, "watch", [&] { Watch(); });

    if (clock.Due(telemetry_event, k)) {
      TelemetryRow row;
      row.truth = sim_->truth();
      row.telemetry = onboard_->telemetry();
      row.sites = static_cast<int>(row.telemetry.sites.size());
      row.telemetry.sites.clear();
      row.state_of_charge = sim_->battery().state_of_charge;
      rows_.push_back(std::move(row));
    }
    if (progress && clock.Due(progress_event, k)) {
      const onboard::Telemetry& telemetry = onboard_->telemetry();
      progress({t, criteria.time_limit_s, telemetry.state, telemetry.trigger,
                static_cast<int>(telemetry.sites.size()),
                sim_->truth().p_W.z() - scenario_.sim.start.p_W.z(), Seconds(start)});
    }

    // when to stop: nothing left to watch, or nothing more can happen in time
    const LandingObservation& o = monitor_->observation();
    if (monitor_->done()) {
      stats_.stop_reason = o.settled         ? "settled"
                           : o.crash_contact ? "crashed"
                           : o.diverged      ? "diverged"
                                             : "contacts_dropped";
      break;
    }
    if (onboard_->telemetry().state == MissionState::kFailed) {
      stats_.stop_reason = "mission_failed";
      break;
    }
    // past the limit, go on only to let a vehicle whose motors stopped in time settle
    const bool settling = o.motors_off_time <= criteria.time_limit_s;
    if (t >= criteria.time_limit_s && !settling) {
      stats_.stop_reason = "time_limit";
      break;
    }
  }

  stats_.energy_wh =
      scenario_.sim.battery.capacity * (initial_charge - sim_->battery().state_of_charge);
  if (stats_.estimation_samples > 0) {
    stats_.estimation_rmse_m = std::sqrt(squared_error_sum_ / stats_.estimation_samples);
  }
  timing_.sim_s = sim_->truth().t;
  timing_.wall_s = Seconds(start);
  timing_.cpu_s = ProcessCpuSeconds() - cpu_start;
}

}  // namespace lander::run
