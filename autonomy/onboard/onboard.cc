#include "autonomy/onboard/onboard.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "autonomy/perception/frame.h"
#include "autonomy/planning/landing_planner.h"
#include "core/validation.h"

namespace lander::onboard {
namespace {

perception::PerceptionOptions WithLayers(perception::PerceptionOptions perception, bool keep) {
  if (keep) {
    perception.paper.keep_layers = true;
    perception.px4.keep_layers = true;
  }
  return perception;
}

double Median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  if (values.size() % 2 == 1) return values[mid];
  const double upper = values[mid];
  const double lower = *std::max_element(values.begin(), values.begin() + mid);
  return 0.5 * (lower + upper);
}

// true when a frame at rate (Hz) is due at t, the last one having run at last (s)
bool Due(double t, double last, double rate) {
  return rate <= 0.0 || t - last >= 1.0 / rate - 1e-9;
}

Eigen::Isometry3d BodyPose(const msgs::StateEstimate& estimate) {
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
  T_W_B.linear() = estimate.q_W_B.normalized().toRotationMatrix();
  T_W_B.translation() = estimate.p_W;
  return T_W_B;
}

}  // namespace

double DetectorTiming::MedianWallMs() const { return Median(wall_ms); }
double DetectorTiming::MedianCpuMs() const { return Median(cpu_ms); }

Onboard::Onboard(const OnboardOptions& options, const Eigen::Vector3d& start_p_W)
    : options_(ValidOrThrow(options, "OnboardOptions")),
      start_p_W_(start_p_W),
      estimator_(options.estimation,
                 start_p_W + options.control.landing.gear_height * Eigen::Vector3d::UnitZ()),
      pipeline_(WithLayers(options.perception, options.artifacts.keep_layers)),
      map_(options.octomap),
      mesh_(options.mesh),
      controller_(options.control),
      mission_(options.mission, start_p_W,
               mission::MissionServices{
                   [this](const msgs::StateEstimate& state, const Eigen::Vector3d& site_W) {
                     return planning::PlanLanding(map_.tree(), state, site_W, options_.planning);
                   },
                   // the street round a designated structure: the lower quartile of the surface
                   // the map saw there (cars and debris on it stand above that)
                   [this](const Eigen::Vector3d& centre_W, double r_in, double r_out) {
                     return map_.SurfaceHeight(centre_W, r_in, r_out, 0.25);
                   }}) {}

void Onboard::OnImu(const msgs::ImuSample& imu) { estimator_.OnImu(imu); }
void Onboard::OnGps(const msgs::GpsFix& fix) { estimator_.OnGps(fix); }
void Onboard::OnBaro(const msgs::BaroSample& baro) { estimator_.OnBaro(baro); }

void Onboard::OnBattery(const msgs::BatteryStatus& battery) {
  telemetry_.state_of_charge = battery.state_of_charge;
  mission_.OnBattery(battery);
}

void Onboard::OnLink(const msgs::LinkStatus& link) {
  telemetry_.link_connected = link.connected;
  mission_.OnLink(link);
}

void Onboard::OnOperator(const mission::OperatorCommand& command) { mission_.OnOperator(command); }

void Onboard::OnStereo(const msgs::StereoFrame& frame) {
  ++telemetry_.frames;
  if (options_.estimation.use_vo) estimator_.OnStereo(frame);
  if (frame.depth.empty()) return;
  const msgs::StateEstimate estimate = estimator_.Estimate();
  // a bad pose would smear the map and misplace every site: only a healthy, aligned estimate
  if (!estimator_.health().aligned || !estimate.healthy) return;
  // the camera pose from the estimated body pose and the camera's mounting
  const Eigen::Isometry3d T_W_C = BodyPose(estimate) * frame.T_B_C;

  using mission::MissionState;
  const MissionState state = mission_.state();
  const bool airborne_search = state == MissionState::kTakeoff || state == MissionState::kSurvey ||
                               state == MissionState::kSelectSite ||
                               state == MissionState::kReturnToLaunch;
  const bool high_enough = estimate.p_W.z() - start_p_W_.z() >= options_.rates.min_detection_height;
  if (airborne_search && high_enough &&
      Due(frame.t, last_detection_t_, options_.rates.detection_rate)) {
    last_detection_t_ = frame.t;
    perception::FrameInput input;
    input.depth = frame.depth;
    input.intrinsics = frame.intrinsics;
    input.T_W_C = T_W_C;
    input.vehicle_p_W = estimate.p_W;
    input.footprint_radius = options_.footprint_radius;
    const int number = pipeline_.frames();
    perception::Stopwatch watch;
    perception::PipelineResult result = pipeline_.Process(input);
    const perception::Elapsed elapsed = watch.Lap();
    detector_timing_.wall_ms.push_back(elapsed.ms);
    detector_timing_.cpu_ms.push_back(elapsed.cpu_ms);
    ++telemetry_.detector_calls;
    sites_ = result.clusters.sites;

    ChoosingFrame kept;
    kept.result = std::move(result);
    kept.depth = frame.depth.clone();
    kept.left = frame.left.clone();
    kept.intrinsics = frame.intrinsics;
    kept.T_W_C = T_W_C;
    kept.t = frame.t;
    kept.frame = number;
    KeepFrame(std::move(kept));
  }

  // mapping runs in every flight state: the planner needs the map around the site too
  const bool flying = state != MissionState::kIdle && state != MissionState::kAligning &&
                      state != MissionState::kLanded;
  if (flying && Due(frame.t, last_mapping_t_, options_.rates.mapping_rate)) {
    last_mapping_t_ = frame.t;
    map_.Insert(frame.depth, frame.intrinsics, T_W_C);
    ++telemetry_.map_insertions;
  }
  if (flying && options_.build_mesh && Due(frame.t, last_mesh_t_, options_.rates.mesh_rate)) {
    last_mesh_t_ = frame.t;
    if (mesh_.Integrate(frame.depth, frame.left, frame.intrinsics, T_W_C).ok()) {
      ++telemetry_.mesh_integrations;
    }
  }
}

void Onboard::KeepFrame(ChoosingFrame frame) {
  recent_frames_.push_back(std::move(frame));
  while (static_cast<int>(recent_frames_.size()) > options_.artifacts.frames_kept) {
    recent_frames_.pop_front();
  }
}

const ChoosingFrame* Onboard::FrameOfSite(int id,
                                          const std::optional<Eigen::Vector3d>& site_W) const {
  if (recent_frames_.empty()) return nullptr;
  const perception::LandingSite* site = nullptr;
  for (const perception::LandingSite& s : sites_) {
    if (s.id == id) site = &s;
  }
  // the frame the site's representative came from, else the newest frame that saw the site,
  // else the newest frame
  const ChoosingFrame* pick = nullptr;
  for (auto it = recent_frames_.rbegin(); it != recent_frames_.rend() && !pick; ++it) {
    if (site && it->frame == site->frame) pick = &*it;
  }
  for (auto it = recent_frames_.rbegin(); it != recent_frames_.rend() && !pick && site_W; ++it) {
    const Eigen::Vector3d p_C = it->T_W_C.inverse() * *site_W;
    if (p_C.z() <= 0.0) continue;
    const double u = it->intrinsics.fx * p_C.x() / p_C.z() + it->intrinsics.cx;
    const double v = it->intrinsics.fy * p_C.y() / p_C.z() + it->intrinsics.cy;
    if (u >= 0 && v >= 0 && u < it->depth.cols && v < it->depth.rows) pick = &*it;
  }
  return pick ? pick : &recent_frames_.back();
}

void Onboard::PickChoosingFrame() {
  const std::optional<int> id = mission_.chosen_site_id();
  if (!id || id == choosing_site_id_ || recent_frames_.empty()) return;
  // a choice replaced by a later one was given up too
  if (choosing_frame_) rejected_frames_.push_back(std::move(*choosing_frame_));
  choosing_frame_ = *FrameOfSite(*id, mission_.target_W());
  choosing_frame_->site_id = *id;
  choosing_site_id_ = id;
}

void Onboard::KeepRejectedFrames() {
  // one plan per cycle: a site tried and not chosen in this cycle is a failed plan
  for (const int id : mission_.tried_sites()) {
    if (!tried_seen_.insert(id).second || id == mission_.chosen_site_id()) continue;
    std::optional<Eigen::Vector3d> site_W;
    for (const perception::LandingSite& s : sites_) {
      if (s.id == id) site_W = s.p_W;
    }
    if (const ChoosingFrame* frame = FrameOfSite(id, site_W)) {
      rejected_frames_.push_back(*frame);
      rejected_frames_.back().site_id = id;
    }
  }
}

msgs::AttitudeThrustSetpoint Onboard::Update(double t) {
  const msgs::StateEstimate estimate = estimator_.Estimate();
  mission::MissionInput input;
  input.t = t;
  input.estimate = estimate;
  input.estimator_aligned = estimator_.health().aligned;
  input.sites = sites_;
  input.control_mode = controller_.mode();
  input.touchdown_time = controller_.summary().touchdown_time;
  mission::MissionCommand command = mission_.Step(input);
  using Kind = mission::MissionCommand::Kind;
  switch (command.kind) {
    case Kind::kKeep:
      break;
    case Kind::kHoldCurrent:
      controller_.HoldCurrent();
      break;
    case Kind::kTrack:
      controller_.Track(std::move(command.reference));
      break;
    case Kind::kLand:
      controller_.Land(std::move(command.reference), command.site_W);
      break;
    case Kind::kCutMotors:
      controller_.CutMotors();
      break;
  }
  PickChoosingFrame();
  KeepRejectedFrames();

  msgs::AttitudeThrustSetpoint setpoint = controller_.Update(estimate);
  setpoint.t = t;

  telemetry_.t = t;
  telemetry_.estimate = estimate;
  telemetry_.estimator_aligned = input.estimator_aligned;
  telemetry_.state = mission_.state();
  telemetry_.trigger = mission_.trigger();
  telemetry_.sites = sites_;
  telemetry_.chosen_site_id = mission_.chosen_site_id();
  if (const std::optional<Eigen::Vector3d> target = mission_.target_W()) {
    telemetry_.chosen_site_W = *target;
  }
  telemetry_.control_mode = controller_.mode();
  telemetry_.control_status = controller_.summary().status;
  telemetry_.touchdown_time = mission_.touchdown_time();
  telemetry_.setpoint = setpoint;
  return setpoint;
}

}  // namespace lander::onboard
