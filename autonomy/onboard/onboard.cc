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

Onboard::Onboard(const OnboardOptions& options)
    : options_(ValidOrThrow(options, "OnboardOptions")),
      estimator_(options.estimation),
      pipeline_(WithLayers(options.perception, options.artifacts.keep_layers)),
      map_(options.octomap),
      surface_(options.surface),
      mesh_(options.mesh),
      controller_(options.control),
      mission_(options.mission,
               mission::MissionServices{
                   [this](const msgs::StateEstimate& state, const Eigen::Vector3d& site_W) {
                     return planning::PlanLanding(map_.tree(), state, site_W, options_.planning,
                                                  SurfaceRound(site_W));
                   },
                   options.latency.planner,
                   // the street round a designated structure: the lower quartile of the surface
                   // the map saw there (cars and debris on it stand above that)
                   [this](const Eigen::Vector3d& centre_W, double r_in, double r_out) {
                     return map_.SurfaceHeight(centre_W, r_in, r_out, 0.25);
                   },
                   [this](const Eigen::Vector3d& site_W, double radius, double z) {
                     return surface_.AreaBelow(site_W.head<2>(), radius, z);
                   }}),
      vo_process_(options.latency.vo),
      detector_process_(options.latency.detector),
      mapping_process_(options.latency.mapping) {}

void Onboard::Advance(double t) {
  // the earliest due first; among equals VO, then mapping, then the detector (the order the
  // frame's consumers ran in when they took no time)
  DelayedProcess* processes[] = {&vo_process_, &mapping_process_, &detector_process_};
  for (;;) {
    DelayedProcess* next = nullptr;
    for (DelayedProcess* p : processes) {
      if (p->due() <= t && (!next || p->due() < next->due())) next = p;
    }
    if (!next) return;
    next->DeliverDue(t);
  }
}

std::shared_ptr<const planning::SurfacePatch> Onboard::SurfaceRound(
    const Eigen::Vector3d& site_W) const {
  auto patch = std::make_shared<planning::SurfacePatch>();
  const double cell = surface_.options().cell_size;
  const double half = options_.planning.collision.DescentClearanceRadius() + cell;
  const Eigen::Vector2i lo = surface_.CellOf(site_W.x() - half, site_W.y() - half);
  const Eigen::Vector2i hi = surface_.CellOf(site_W.x() + half, site_W.y() + half);
  patch->cell_size = cell;
  patch->origin_W = surface_.CellCentre(lo).array() - 0.5 * cell;
  patch->cols = hi.x() - lo.x() + 1;
  patch->rows = hi.y() - lo.y() + 1;
  patch->top.reserve(static_cast<size_t>(patch->cols) * patch->rows);
  for (int row = lo.y(); row <= hi.y(); ++row) {
    for (int col = lo.x(); col <= hi.x(); ++col) {
      patch->top.push_back(static_cast<float>(surface_.TopOf({col, row})));
    }
  }
  return patch;
}

void Onboard::OnImu(const msgs::ImuSample& imu) {
  Advance(imu.t);
  estimator_.OnImu(imu);
}

void Onboard::OnGps(const msgs::GpsFix& fix) {
  Advance(fix.t);
  estimator_.OnGps(fix);
}

void Onboard::OnBaro(const msgs::BaroSample& baro) {
  Advance(baro.t);
  estimator_.OnBaro(baro);
}

void Onboard::OnMag(const msgs::MagSample& mag) {
  Advance(mag.t);
  estimator_.OnMag(mag);
}

void Onboard::OnBattery(const msgs::BatteryStatus& battery) {
  Advance(battery.t);
  telemetry_.state_of_charge = battery.state_of_charge;
  mission_.OnBattery(battery);
}

void Onboard::OnLink(const msgs::LinkStatus& link) {
  Advance(link.t);
  telemetry_.link_connected = link.connected;
  mission_.OnLink(link);
}

void Onboard::OnOperator(const mission::OperatorCommand& command) { mission_.OnOperator(command); }

void Onboard::OnStereo(const msgs::StereoFrame& frame) {
  Advance(frame.t);
  ++telemetry_.frames;
  if (options_.estimation.use_vo && estimator_.health().aligned) {
    // tracked when taken (its keyframes follow the frames it takes), fused when delivered, at
    // the frame's time
    if (!vo_process_.Busy(frame.t)) {
      estimation::VoResult vo = estimator_.Track(frame);
      vo_process_.Submit(frame.t, [this, t = frame.t, vo = std::move(vo), T_B_C = frame.T_B_C] {
        estimator_.OnVo(t, vo, T_B_C);
      });
    } else {
      vo_process_.Submit(frame.t, {});  // counted as dropped
    }
  }
  telemetry_.vo_frames_dropped = vo_process_.dropped();
  if (frame.depth.empty()) return;
  const msgs::StateEstimate estimate = estimator_.Estimate();
  // a bad pose would smear the map and misplace every site: only a healthy, aligned estimate
  if (!estimator_.health().aligned || !estimate.healthy) return;
  // the camera pose from the estimated body pose and the camera's mounting
  const Eigen::Isometry3d T_W_C = BodyPose(estimate) * frame.T_B_C;
  // the inputs outlive the frame when a process takes time
  const bool late = options_.latency.detector > 0.0 || options_.latency.mapping > 0.0;
  const cv::Mat depth = late ? frame.depth.clone() : frame.depth;

  using mission::MissionState;
  const MissionState state = mission_.state();
  const bool airborne_search = state == MissionState::kTakeoff || state == MissionState::kSurvey ||
                               state == MissionState::kSelectSite ||
                               state == MissionState::kReturnToLaunch;
  const double launch_z = mission_.launch_W() ? mission_.launch_W()->z() : 0.0;
  const bool high_enough =
      mission_.launch_W() && estimate.p_W.z() - launch_z >= options_.rates.min_detection_height;
  if (airborne_search && high_enough &&
      Due(frame.t, last_detection_t_, options_.rates.detection_rate)) {
    perception::FrameInput input;
    input.depth = depth;
    input.intrinsics = frame.intrinsics;
    input.T_W_C = T_W_C;
    input.vehicle_p_W = estimate.p_W;
    input.footprint_radius = options_.footprint_radius;
    msgs::StereoFrame kept;  // what the choosing frame keeps of it
    kept.t = frame.t;
    kept.left = late ? frame.left.clone() : frame.left;
    if (detector_process_.Submit(frame.t, [this, input = std::move(input), kept = std::move(kept)] {
          Detect(input, kept);
        })) {
      last_detection_t_ = frame.t;
      ++telemetry_.detector_frames_taken;
    }
    telemetry_.detector_frames_dropped = detector_process_.dropped();
  }

  // mapping runs in every flight state: the planner needs the map around the site too
  const bool flying = state != MissionState::kIdle && state != MissionState::kAligning &&
                      state != MissionState::kLanded;
  if (flying && Due(frame.t, last_mapping_t_, options_.rates.mapping_rate)) {
    if (mapping_process_.Submit(frame.t, [this, depth, intrinsics = frame.intrinsics, T_W_C] {
          map_.Insert(depth, intrinsics, T_W_C);
          surface_.Insert(depth, intrinsics, T_W_C);
          ++telemetry_.map_insertions;
        })) {
      last_mapping_t_ = frame.t;
    }
    telemetry_.map_frames_dropped = mapping_process_.dropped();
  }
  // the operator's mesh: nothing on board acts on it, so it takes no modelled time
  if (flying && options_.build_mesh && Due(frame.t, last_mesh_t_, options_.rates.mesh_rate)) {
    last_mesh_t_ = frame.t;
    if (mesh_.Integrate(frame.depth, frame.left, frame.intrinsics, T_W_C).ok()) {
      ++telemetry_.mesh_integrations;
    }
  }
}

void Onboard::Detect(const perception::FrameInput& input, const msgs::StereoFrame& frame) {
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
  kept.depth = input.depth.clone();
  kept.left = frame.left.clone();
  kept.intrinsics = input.intrinsics;
  kept.T_W_C = input.T_W_C;
  kept.t = frame.t;
  kept.frame = number;
  KeepFrame(std::move(kept));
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
  Advance(t);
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
  setpoint.t = t + options_.latency.mpc;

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
