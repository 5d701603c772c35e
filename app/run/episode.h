#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/run/landing_monitor.h"
#include "app/run/landing_score.h"
#include "app/scenario/scenario.h"
#include "app/scoring/detection_score.h"
#include "app/scoring/seen_mask.h"
#include "autonomy/onboard/onboard.h"
#include "render/stereo_rig.h"
#include "sim/simulator.h"
#include "worlds/generator.h"
#include "worlds/ground_truth.h"

namespace lander::run {

// one row of telemetry.csv and of the flown trajectory: ground truth beside what the vehicle knew
struct TelemetryRow {
  sim::VehicleTruth truth;
  onboard::Telemetry telemetry;  // sites are dropped from the rows (only their count is kept)
  int sites = 0;                 // sparse sites known on board
  double state_of_charge = 1.0;  // of the simulated battery
};

// what the caller's progress line shows, about every progress_period of sim time
struct Progress {
  double t = 0.0;           // s, sim time
  double time_limit = 0.0;  // s
  mission::MissionState state = mission::MissionState::kIdle;
  mission::LandingTrigger trigger = mission::LandingTrigger::kNone;
  int sites = 0;          // sparse sites known on board
  double altitude = 0.0;  // m, true height of the body above launch
  double wall_s = 0.0;    // s since the run began
};

// wall-clock figures: the only part of a run that differs between runs of the same seed
struct EpisodeTiming {
  double sim_s = 0.0;    // s of simulated time
  double wall_s = 0.0;   // s of wall time for the loop
  double setup_s = 0.0;  // s to build the world's model, ground truth, rig and on-board stack
  // s of wall time per stage of the loop: physics, render, onboard_stereo, onboard_update,
  // onboard_sensors, watch
  std::map<std::string, double> stages_s;
  // the same in cpu time of the process: on a loaded machine the wall figures overstate what
  // the run costs, these do not
  double cpu_s = 0.0;
  std::map<std::string, double> stages_cpu_s;
  double RealTimeFactor() const { return wall_s > 0.0 ? sim_s / wall_s : 0.0; }
  double CpuRealTimeFactor() const { return cpu_s > 0.0 ? sim_s / cpu_s : 0.0; }
};

// what a run measured besides the landing itself
struct EpisodeStats {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double trigger_time = kNaN;  // s, first cycle with a landing signal in force
  mission::LandingTrigger trigger = mission::LandingTrigger::kNone;  // the first one
  double energy_wh = 0.0;           // Wh drawn from the battery over the run
  double estimation_rmse_m = kNaN;  // m, rms |p_est - p_true| over the aligned, airborne cycles
  int estimation_samples = 0;
  // how far the estimator started from the truth when its at-rest alignment finished
  double initial_error_m = kNaN;        // m, |p_est - p_true|
  double initial_yaw_error_deg = kNaN;  // deg, estimated heading minus the true one
  double aligned_at_s = kNaN;           // s, when the alignment finished
  int frames_rendered = 0;
  bool operator_command_sent = false;
  std::string stop_reason;  // why the loop ended: settled, crashed, time_limit, mission_failed, ...
};

// one scenario flown once: the world in MuJoCo, the stereo rig, the whole on-board stack, the
// landing watched on ground truth (the lockstep loop of DESIGN.md)
class Episode {
 public:
  // builds the simulator on the world, its ground truth, the rig and the on-board stack; throws
  // std::runtime_error when the world does not compile or a component refuses its options
  Episode(const scenario::Scenario& scenario, worlds::World world);
  ~Episode();

  // flies until the vehicle settled after its landing, crashed, the mission gave up, or the time
  // limit passed. progress (may be empty) is called every progress_period seconds of sim time
  void Run(const std::function<void(const Progress&)>& progress, double progress_period = 1.0);

  const scenario::Scenario& scenario() const { return scenario_; }
  const worlds::World& world() const { return world_; }
  const worlds::GroundTruth& ground_truth() const { return *ground_truth_; }
  const sim::Simulator& simulator() const { return *sim_; }
  const onboard::Onboard& onboard() const { return *onboard_; }
  const LandingObservation& observation() const { return monitor_->observation(); }
  LandingScore Score() const;
  // the final sites against the ground-truth safety map, over the cells the camera's view covered
  // at the detector's frames
  scoring::DetectionScore Detection() const;
  const EpisodeStats& stats() const { return stats_; }
  const EpisodeTiming& timing() const { return timing_; }
  const std::vector<TelemetryRow>& telemetry() const { return rows_; }

 private:
  void Watch();
  void StrikeDebugFault() const;
  // the estimator's error at the moment its alignment finished (once)
  void RecordAlignment();

  scenario::Scenario scenario_;
  worlds::World world_;
  std::unique_ptr<sim::Simulator> sim_;
  std::unique_ptr<worlds::GroundTruth> ground_truth_;
  std::unique_ptr<render::StereoRig> rig_;
  std::unique_ptr<onboard::Onboard> onboard_;
  perception::SafetyGrid safety_grid_;
  std::unique_ptr<scoring::SeenMask> seen_;
  std::unique_ptr<LandingMonitor> monitor_;  // made once the ground truth exists
  EpisodeStats stats_;
  EpisodeTiming timing_;
  std::vector<TelemetryRow> rows_;
  double squared_error_sum_ = 0.0;
};

}  // namespace lander::run
