#include "app/run/result_json.h"

#include <cmath>

#include "app/run/criteria.h"

namespace lander::run {
namespace {

using Json = nlohmann::ordered_json;

// NaN and infinities have no JSON form: null says "not measured"
Json Number(double x) { return std::isfinite(x) ? Json(x) : Json(); }

Json Vector(const Eigen::Vector3d& v) {
  if (!v.allFinite()) return Json();
  return Json::array({v.x(), v.y(), v.z()});
}

}  // namespace

Json ResultJson(const Episode& episode, const scoring::DetectionScore& detection) {
  const scenario::Scenario& s = episode.scenario();
  const LandingObservation& o = episode.observation();
  const LandingScore score = episode.Score();
  const EpisodeStats& stats = episode.stats();
  const onboard::Onboard& onboard = episode.onboard();
  const onboard::Telemetry& telemetry = onboard.telemetry();

  Json result;
  result["scenario"] = s.name;
  result["seed"] = s.seed;
  // ok: the run is valid and scored; error: the physics broke (diverged, contacts dropped) and
  // the run says nothing of the landing system
  result["status"] = score.error ? "error" : "ok";
  result["success"] = score.success;
  result["failure_reason"] = ToString(score.reason);
  result["detail"] = score.detail;

  const bool to_site = o.target == TargetKind::kSite;
  Json landing;
  landing["target"] = o.target == TargetKind::kSite     ? "site"
                      : o.target == TargetKind::kLaunch ? "launch"
                                                        : "none";
  landing["target_W"] = Vector(o.target_W);
  landing["slope_deg"] = Number(score.slope_deg);
  landing["roughness_m"] = Number(score.roughness_m);
  landing["protrusion_m"] = Number(score.protrusion_m);
  landing["tilt_deg"] = Number(score.tilt_deg);
  landing["impact_speed_mps"] = Number(score.impact_speed_mps);
  landing["max_bounce_m"] = Number(score.max_bounce_m);
  landing["touchdown_error_m"] = Number(score.touchdown_error_m);
  landing["site_gt_safe"] = to_site ? Json(score.site_gt_safe) : Json();
  landing["touchdown_gt_safe"] = score.touchdown_gt_safe;
  landing["touched_down"] = o.touched_down;
  landing["touchdown_time_s"] = Number(o.touchdown_time);
  landing["touchdown_W"] = Vector(o.touchdown_p_W);
  landing["rest_W"] = Vector(o.settled_p_W);
  // null after a return to launch: the abandoned site is not what the landing is scored against
  landing["chosen_site_id"] =
      to_site && telemetry.chosen_site_id ? Json(*telemetry.chosen_site_id) : Json();
  landing["chosen_site_W"] = to_site ? Vector(o.target_W) : Json();
  landing["touchdowns"] = o.touchdowns_after_landing;
  landing["motors_off_time_s"] = Number(o.motors_off_time);
  landing["crash_part"] = o.crash_contact ? Json(o.crash_part) : Json();
  // the designated structure (null without one) and the rest point against it
  landing["target_id"] = score.target_id >= 0 ? Json(score.target_id) : Json();
  landing["on_target"] = score.target_id >= 0 ? Json(score.on_target) : Json();
  landing["height_above_ground_m"] = Number(score.height_above_ground_m);
  result["landing"] = landing;

  const worlds::SafetyOptions& safety = episode.ground_truth().options().safety;
  result["scoring"] = {{"footprint_radius_m", safety.footprint_radius},
                       {"max_slope_deg", safety.max_slope_deg},
                       {"max_roughness_m", safety.max_roughness},
                       {"max_protrusion_m", safety.max_protrusion}};
  // every criterion with its measured value and threshold, in the grader's order
  result["criteria"] = CriteriaJson(SuccessCriteriaTable(o, score, s.success));

  Json mission;
  mission["trigger"] = mission::ToString(stats.trigger);
  mission["trigger_time_s"] = Number(stats.trigger_time);
  mission["time_to_land_s"] = Number(o.touchdown_time - stats.trigger_time);
  mission["energy_wh"] = stats.energy_wh;
  mission["final_state"] = mission::ToString(telemetry.state);
  mission["operator_command_sent"] = stats.operator_command_sent;
  mission["sites_known"] = telemetry.sites.size();
  mission["plan_attempts"] = onboard.mission().plan_attempts();
  Json decisions = Json::array();
  for (const mission::DecisionLogEntry& d : onboard.decisions()) {
    decisions.push_back({{"t", d.t},
                         {"from", mission::ToString(d.from)},
                         {"to", mission::ToString(d.to)},
                         {"trigger", mission::ToString(d.trigger)},
                         {"site", d.site_id},
                         {"reason", d.reason}});
  }
  mission["decisions"] = decisions;
  result["mission"] = mission;

  const perception::SiteEvaluation& e = detection.evaluation;
  const bool scored = detection.status == scoring::ScoringStatus::kOk;
  result["detection"] = {{"precision", scored ? Number(detection.precision) : Json()},
                         {"recall", scored ? Number(detection.recall) : Json()},
                         {"message", detection.message},
                         {"sites", e.sites},
                         {"safe_sites", e.safe_sites},
                         {"safe_regions", e.safe_regions},
                         {"regions_with_site", e.regions_with_site},
                         {"seen_cells", detection.seen_cells},
                         {"seen_safe_cells", detection.seen_safe_cells},
                         {"detector_calls", telemetry.detector_calls},
                         // frames the detector was due to take while still busy with an earlier
                         // one (onboard.latency.detector); also under timing, but this copy is
                         // part of what a seed must reproduce
                         {"frames_dropped", telemetry.detector_frames_dropped}};
  const estimation::StateEstimator& estimator = onboard.estimator();
  const estimation::AlignmentReport& alignment = estimator.alignment();
  result["estimation"] = {{"rmse_m", Number(stats.estimation_rmse_m)},
                          {"samples", stats.estimation_samples},
                          {"initial_error_m", Number(stats.initial_error_m)},
                          {"initial_yaw_error_deg", Number(stats.initial_yaw_error_deg)},
                          {"aligned_at_s", Number(stats.aligned_at_s)},
                          {"alignment_gps_fixes", alignment.gps_fixes},
                          {"alignment_without_gps", alignment.gps_prior},
                          {"heading_updates", estimator.filter().heading_counts().fused},
                          {"vo_replays", estimator.health().vo_replays},
                          {"vo_too_late", estimator.health().vo_too_late}};
  const sim::AttitudeErrorStats& attitude = episode.simulator().autopilot_attitude_error();
  result["autopilot"] = {{"attitude_error_deg",
                          {{"rms", Number(attitude.RmsDeg())}, {"max", Number(attitude.MaxDeg())}}},
                         {"samples", attitude.samples}};
  result["run"] = {{"stop_reason", stats.stop_reason},
                   {"sim_end_s", o.end_time},
                   {"frames", stats.frames_rendered},
                   {"map_insertions", telemetry.map_insertions},
                   {"depth_mode", render::DepthModeName(s.depth.depth_mode)},
                   {"gt_safe_fraction", episode.ground_truth().SafeFraction()}};
  const sim::Simulator& sim = episode.simulator();
  result["physics"] = {{"peak_contacts", sim.peak_contacts()},
                       {"contact_capacity", sim.contact_capacity()},
                       {"peak_constraints", sim.peak_constraints()},
                       {"constraint_capacity", sim.constraint_capacity()},
                       {"contacts_dropped", sim.contacts_dropped()}};

  const EpisodeTiming& timing = episode.timing();
  Json stages = Json::object();
  for (const auto& [name, seconds] : timing.stages_s) stages[name] = seconds;
  Json stages_cpu = Json::object();
  for (const auto& [name, seconds] : timing.stages_cpu_s) stages_cpu[name] = seconds;
  result["timing"] = {{"sim_s", timing.sim_s},
                      {"wall_s", timing.wall_s},
                      {"rtf", timing.RealTimeFactor()},
                      {"cpu_s", timing.cpu_s},
                      {"rtf_cpu", timing.CpuRealTimeFactor()},
                      {"setup_s", timing.setup_s},
                      {"detector_ms_median", Number(onboard.detector_timing().MedianWallMs())},
                      {"detector_cpu_ms_median", Number(onboard.detector_timing().MedianCpuMs())},
                      // modelled, in sim time (onboard.latency): deterministic, unlike the rest
                      {"frames_dropped",
                       {{"detector", telemetry.detector_frames_dropped},
                        {"vo", telemetry.vo_frames_dropped},
                        {"mapping", telemetry.map_frames_dropped}}},
                      {"stages_s", stages},
                      {"stages_cpu_s", stages_cpu}};
  return result;
}

Json DeterministicPart(Json result) {
  result.erase("timing");
  return result;
}

}  // namespace lander::run
