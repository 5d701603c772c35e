// the estimator in the simulator: a 120 s lawn-mower survey at 0.5 m/s, 10 m above a rubble
// world, with the stereo pair rendered at 20 Hz (as in the paper). the flight is flown and
// rendered once; the estimator configurations replay its sensor messages.
#include "tests/support/survey.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "autonomy/estimation/state_estimator.h"
#include "autonomy/estimation/stereo_vo.h"
#include "autonomy/mission/leg_path.h"
#include "core/time_window.h"

namespace lander::estimation {
namespace {

struct SurveyOptions {
  // m, side of the square world: the survey's view spans about 28 m x 28 m. the renderer draws
  // every triangle of the ground's heightfield, so a smaller, coarser one renders faster (the
  // preset's 0.1 m is 2.6x slower)
  test_support::SurveyWorldSpec world{"collapsed_block", 5, 36.0, 0.2};
  test_support::FlownSurveyOptions flight;  // 10 m up, 0.5 m/s (paper), 120 s
  double leg_length = 16.0;                 // m, one lawn-mower leg along x_W
  double leg_spacing = 4.0;                 // m between legs along y_W
  StereoVoOptions vo;
};

// one recorded event, in the order the simulator produced them: what the estimator may see (imu,
// baro, gps, compass, vo results of the rendered frames), with ground truth beside it for
// scoring only
struct SurveyEvent {
  enum class Kind { kImu, kBaro, kGps, kMag, kVo } kind;
  msgs::ImuSample imu;
  msgs::BaroSample baro;
  msgs::GpsFix gps;
  msgs::MagSample mag;
  VoResult vo;
  double t = 0.0;                // s, sim time of the event
  Eigen::Vector3d true_p_W;      // m, body origin (scoring only)
  Eigen::Isometry3d true_T_W_C;  // the left camera's true pose (kVo only, scoring only)
};

// the flown survey, recorded once so that several estimator configurations replay it
struct SurveyFlight : test_support::FlownSurvey {
  std::vector<SurveyEvent> events;
};

// the lawn-mower corners at altitude from two spacings south of the launch point, more lanes than
// the survey time needs; the first lane is entered above the launch point, and the route ends
// where the last lane would begin
std::vector<Eigen::Vector3d> Route(const SurveyOptions& o) {
  const double half = 0.5 * o.leg_length, y0 = -2.0 * o.leg_spacing;
  std::vector<Eigen::Vector3d> route = mission::LawnMowerCorners(
      {-half, y0}, {half, y0 + 12 * o.leg_spacing}, o.flight.altitude, o.leg_spacing);
  route.front().x() = 0.0;
  route.pop_back();
  return route;
}

// flies the survey with stereo vo on every rendered frame (throws on a bad world or options)
SurveyFlight FlySurvey(const SurveyOptions& options) {
  const worlds::World world = test_support::GenerateSurveyWorld(options.world);
  test_support::FlownSurveyOptions flight_options = options.flight;
  // ground-truth depth; the right view only when the vo searches it
  flight_options.rig.right_view = options.vo.point_source == VoPointSource::kRowSearch;
  StereoVo vo(options.vo);
  SurveyFlight flight;
  const sim::VehicleTruth* truth = nullptr;  // this step's
  const auto record = [&](SurveyEvent::Kind kind) -> SurveyEvent& {
    SurveyEvent& e = flight.events.emplace_back();
    e.kind = kind;
    e.t = truth->t;
    e.true_p_W = truth->p_W;
    return e;
  };
  static_cast<test_support::FlownSurvey&>(flight) = test_support::FlySurvey(
      world.mjcf, Route(options), flight_options,
      [&](const sim::StepEvents& events, const sim::VehicleTruth& step_truth) {
        truth = &step_truth;
        if (events.imu) record(SurveyEvent::Kind::kImu).imu = *events.imu;
        if (events.baro) record(SurveyEvent::Kind::kBaro).baro = *events.baro;
        if (events.gps) record(SurveyEvent::Kind::kGps).gps = *events.gps;
        if (events.mag) record(SurveyEvent::Kind::kMag).mag = *events.mag;
      },
      [&](const test_support::SurveyFrame& frame) {
        if (!frame.rendered.status.ok()) return;
        SurveyEvent& e = record(SurveyEvent::Kind::kVo);
        e.vo = vo.Track(frame.rendered.frame);
        e.true_T_W_C = frame.T_W_C;
      });
  return flight;
}

struct Replay {
  double rmse = 0.0;            // m, position error over the survey's frames
  double final_error = 0.0;     // m, at the end of the survey
  double window_max = 0.0;      // m, largest error inside the dropout window
  double window_end = 0.0;      // m, error when the dropout window closes
  double distance = 0.0;        // m flown from the launch to the end of the survey
  double last_vo_fused = -1.0;  // s
  int vo_rejected = 0;
};

// runs one estimator over the recorded flight. a gps fix inside `dropout` is marked invalid
// exactly as sim::GpsModel does with GpsOptions::dropouts (it draws the noise of every fix
// either way, so the fixes outside the window are the ones the simulator would give)
Replay ReplayFlight(const SurveyFlight& flight, bool use_gps,
                    std::optional<TimeWindow> dropout = {}) {
  const SurveyEvent& first = flight.events.front();
  // aligned at rest from the recorded sensors; without GPS at the launch point at once (the
  // origin of W, where the flight starts), before the vehicle leaves the ground
  StateEstimatorOptions options;
  if (!use_gps) options.alignment.gps_timeout = 0.0;
  StateEstimator estimator(options);
  Replay r;
  double sum2 = 0.0;
  int n = 0;
  Eigen::Vector3d last_p_W = first.true_p_W;
  bool window_closed = false;
  for (const SurveyEvent& e : flight.events) {
    r.distance += (e.true_p_W - last_p_W).norm();
    last_p_W = e.true_p_W;
    switch (e.kind) {
      case SurveyEvent::Kind::kImu:
        estimator.OnImu(e.imu);
        break;
      case SurveyEvent::Kind::kBaro:
        estimator.OnBaro(e.baro);
        break;
      case SurveyEvent::Kind::kMag:
        estimator.OnMag(e.mag);
        break;
      case SurveyEvent::Kind::kGps: {
        if (!use_gps) break;
        msgs::GpsFix fix = e.gps;
        if (dropout && dropout->Contains(fix.t)) {
          fix.valid = false;
          fix.p_W.setZero();
        }
        estimator.OnGps(fix);
        break;
      }
      case SurveyEvent::Kind::kVo:
        estimator.OnVo(e.t, e.vo, flight.T_B_C);
        break;
    }
    if (e.kind != SurveyEvent::Kind::kVo || e.t < flight.survey_start) continue;
    const double error = (estimator.Estimate().p_W - e.true_p_W).norm();
    sum2 += error * error;
    ++n;
    r.final_error = error;
    if (dropout && dropout->Contains(e.t)) r.window_max = std::max(r.window_max, error);
    if (dropout && !window_closed && e.t >= dropout->end) {
      r.window_end = error;
      window_closed = true;
    }
  }
  r.rmse = std::sqrt(sum2 / std::max(n, 1));
  r.last_vo_fused = estimator.health().last_vo_fused;
  r.vo_rejected = estimator.filter().pose_counts().rejected;
  return r;
}

// visual odometry alone over the survey: its keyframe-relative poses chained from the true
// camera pose at the survey's first frame, against the true camera path
struct VoChain {
  double end_error = 0.0;  // m, chained end point against the truth
  double distance = 0.0;   // m travelled by the camera over the survey
  int frames = 0, tracked = 0, failed = 0, relocalised = 0;
};

VoChain ChainVo(const SurveyFlight& flight) {
  VoChain c;
  bool started = false;
  Eigen::Isometry3d T_W_Ckf = Eigen::Isometry3d::Identity(), T_W_C = T_W_Ckf, last_true = T_W_Ckf;
  for (const SurveyEvent& e : flight.events) {
    if (e.kind != SurveyEvent::Kind::kVo || e.t < flight.survey_start) continue;
    ++c.frames;
    const VoResult& vo = e.vo;
    if (!started) {
      T_W_C = e.true_T_W_C;
      T_W_Ckf = vo.status == VoStatus::kTracking && vo.became_keyframe < 0
                    ? e.true_T_W_C * vo.T_Ckf_C.inverse()
                    : e.true_T_W_C;
      last_true = e.true_T_W_C;
      started = true;
      continue;
    }
    c.distance += (e.true_T_W_C.translation() - last_true.translation()).norm();
    last_true = e.true_T_W_C;
    switch (vo.status) {
      case VoStatus::kFailed:
        ++c.failed;
        break;
      case VoStatus::kNewKeyframe:
        // the chain has no motion across a lost keyframe: it carries on from the last pose
        ++c.relocalised;
        T_W_Ckf = T_W_C;
        break;
      case VoStatus::kTracking:
        ++c.tracked;
        T_W_C = T_W_Ckf * vo.T_Ckf_C;
        if (vo.became_keyframe >= 0) T_W_Ckf = T_W_C;
        break;
    }
  }
  c.end_error = (T_W_C.translation() - last_true.translation()).norm();
  return c;
}

TEST(EstimationSim, LawnMowerSurveyOverRubble) {
  const SurveyOptions options;
  const SurveyFlight flight = FlySurvey(options);
  ASSERT_FALSE(flight.crashed);
  ASSERT_EQ(flight.render_failures, 0);
  ASSERT_GT(flight.survey_end - flight.survey_start, options.flight.survey_duration - 0.1);
  std::printf("  flight: %d frames, survey %.1f..%.1f s\n", flight.frames, flight.survey_start,
              flight.survey_end);

  // vo alone on the rendered rubble frames
  const VoChain chain = ChainVo(flight);
  std::printf(
      "  measured: vo over the survey: %d frames, %d tracked, %d failed, %d relocalised; "
      "end-point error %.3f m over %.1f m (%.2f%%)\n",
      chain.frames, chain.tracked, chain.failed, chain.relocalised, chain.end_error, chain.distance,
      100.0 * chain.end_error / chain.distance);
  EXPECT_EQ(chain.failed, 0);
  EXPECT_EQ(chain.relocalised, 0);
  EXPECT_LE(chain.end_error, 0.02 * chain.distance);

  // gps + vo: position rmse over the survey
  const Replay fused = ReplayFlight(flight, true);
  std::printf("  measured: gps + vo: position rmse %.3f m, vo rejected %d\n", fused.rmse,
              fused.vo_rejected);
  EXPECT_LE(fused.rmse, 0.3);
  EXPECT_GT(fused.last_vo_fused, flight.survey_end - 1.0);

  // a 30 s gps dropout in the middle of the survey: imu + vo + baro carry on
  const TimeWindow dropout{flight.survey_start + 45.0, flight.survey_start + 75.0};
  const Replay dropped = ReplayFlight(flight, true, dropout);
  std::printf(
      "  measured: 30 s gps dropout: largest error inside %.3f m, at its end %.3f m; rmse over "
      "the survey %.3f m\n",
      dropped.window_max, dropped.window_end, dropped.rmse);
  EXPECT_LE(dropped.window_max, 1.5);

  // no gps at all: imu + vo + baro from the launch point
  const Replay dark = ReplayFlight(flight, false);
  std::printf("  measured: no gps: final error %.3f m over %.1f m flown (%.2f%%)\n",
              dark.final_error, dark.distance, 100.0 * dark.final_error / dark.distance);
  EXPECT_LE(dark.final_error, 0.02 * dark.distance);
  EXPECT_GT(dark.last_vo_fused, flight.survey_end - 1.0);
}

}  // namespace
}  // namespace lander::estimation
