#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "autonomy/estimation/eskf.h"
#include "autonomy/estimation/stereo_vo.h"
#include "autonomy/msgs/baro_sample.h"
#include "autonomy/msgs/gps_fix.h"
#include "autonomy/msgs/imu_sample.h"
#include "autonomy/msgs/mag_sample.h"
#include "autonomy/msgs/state_estimate.h"
#include "autonomy/msgs/stereo_frame.h"

namespace lander::estimation {

// how the estimator starts: from what the vehicle senses at rest on the ground, never from
// where it was put. roll and pitch from the mean accelerometer, the heading from the mean
// compass reading, the position from the mean of the GPS fixes (so it starts with the GPS
// error), the height from the mean barometer reading.
struct AlignmentOptions {
  double time = 1.0;      // s at rest averaging the sensors, at least
  int min_gps_fixes = 5;  // valid fixes averaged for the start position, at least
  // s after `time` without min_gps_fixes: start GPS-less at prior_p_W (the origin of W is the
  // launch point the operator surveyed) with prior_sigma; the heading always needs the compass
  double gps_timeout = 10.0;
  Eigen::Vector3d prior_p_W = Eigen::Vector3d::Zero();  // m, ground point under the feet
  double prior_sigma = 1.0;                             // m, 1-sigma of that prior per axis
  double gear_height = 0.25;  // m, body origin above the ground point (prior only)
  // uT, horizontal strength of the earth's field in the vehicle's field model (with the
  // reading's sigma, the heading noise of one reading)
  double horizontal_field = 21.0;

  std::string Validate() const;
};

struct StateEstimatorOptions {
  EskfOptions eskf;
  StereoVoOptions vo;
  AlignmentOptions alignment;
  bool use_vo = true;   // fuse visual odometry when stereo frames arrive
  bool use_mag = true;  // fuse the compass heading in flight (the alignment always uses it)
  // the VO covariance counts only image noise; this factor covers what it leaves out, above all
  // the depth error of the keyframe's points, which every frame against that keyframe shares.
  // measured over textured ground 10 m below (tests/estimation): the relative-pose error runs
  // about six times the image-noise sigma, along the rotation-translation ambiguity of a
  // distant, nearly planar scene
  double vo_covariance_scale = 36.0;
  // s of sensor history kept so that a measurement computed late (a VO result delivered after
  // its latency) is fused at its own time: the filter goes back to its state then and replays
  // the sensor messages since, as the MSF framework the paper uses does (Lynen et al. 2013).
  // a result older than this is dropped; 0 keeps no history (late results are dropped)
  double replay_window = 0.5;

  std::string Validate() const;
};

// what the alignment found, for telemetry and the run's report
struct AlignmentReport {
  double t = -1.0;  // s, when it finished (-1: not yet)
  int gps_fixes = 0;
  int mag_readings = 0;
  int baro_readings = 0;
  bool gps_prior = false;  // no GPS: started at the prior position
  Eigen::Vector3d position_sigma = Eigen::Vector3d::Zero();  // m, the start's 1-sigma
};

// health of each aiding source, for telemetry and the mission's decisions
struct EstimatorHealth {
  bool aligned = false;        // the at-rest alignment finished
  double last_gps_fused = -1;  // s, sim time of the last fused fix (-1: never)
  double last_vo_fused = -1;   // s, sim time of the last fused VO pose (-1: never)
  VoStatus vo_status = VoStatus::kFailed;
  std::string vo_message;
  int vo_replays = 0;   // VO results fused in the past by going back and replaying
  int vo_too_late = 0;  // VO results older than the replay window: dropped
};

// the on-board estimator: at-rest alignment, then the error-state EKF driven by the IMU and
// corrected by GPS, barometer, compass heading and stereo VO. a VO pose is relative to its
// keyframe, whose pose the filter keeps as a stochastic clone, so the relative measurement is
// fused consistently.
class StateEstimator {
 public:
  // throws std::invalid_argument on invalid options
  explicit StateEstimator(const StateEstimatorOptions& options);

  // starts from a known state instead of the at-rest alignment (a scenario that starts in the
  // air, or a hand-over from another estimator)
  void Initialize(double t, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                  const Eigen::Quaterniond& q_W_B);

  void OnImu(const msgs::ImuSample& imu);
  void OnGps(const msgs::GpsFix& fix);
  void OnBaro(const msgs::BaroSample& baro);
  void OnMag(const msgs::MagSample& mag);
  // tracks the frame and fuses the result now; T_B_C of the frame places the camera on the body
  void OnStereo(const msgs::StereoFrame& frame);
  // the VO of a frame (empty result before the alignment: the VO starts with the filter)
  VoResult Track(const msgs::StereoFrame& frame);
  // a VO result of a frame taken at sim time t (s) by a camera at T_B_C on the body: computed
  // here (OnStereo), in its own thread and delivered late, or replayed from a recording. a
  // result older than the filter is fused at its time t (see replay_window). a pose is fused
  // only relative to the keyframe the filter has cloned
  void OnVo(double t, const VoResult& vo, const Eigen::Isometry3d& T_B_C);

  msgs::StateEstimate Estimate() const;
  const EstimatorHealth& health() const { return health_; }
  const AlignmentReport& alignment() const { return alignment_; }
  const Eskf& filter() const { return eskf_; }

 private:
  using Message = std::variant<msgs::ImuSample, msgs::GpsFix, msgs::BaroSample, msgs::MagSample>;
  struct Logged {
    double t;     // s, the message's time
    Eskf before;  // the filter just before it
    Message message;
  };

  void Accumulate(const Message& message);
  void TryAlign(double t);
  void Apply(const Message& message);  // to the aligned filter
  void Log(const Message& message);    // applies it and keeps it for replays
  void FuseVo(double t, const VoResult& vo, const Eigen::Isometry3d& T_B_C);

  StateEstimatorOptions options_;
  Eskf eskf_;
  StereoVo vo_;
  EstimatorHealth health_;
  AlignmentReport alignment_;
  // alignment: sums of what was sensed at rest
  Eigen::Vector3d force_sum_B_ = Eigen::Vector3d::Zero();
  int force_count_ = 0;
  Eigen::Vector3d field_sum_B_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gps_sum_W_ = Eigen::Vector3d::Zero();
  double gps_sigma_horizontal_ = 0.0, gps_sigma_vertical_ = 0.0;  // m, of the last fix
  double baro_sum_ = 0.0;
  std::optional<double> first_imu_t_;  // s
  std::deque<Logged> log_;             // the messages of the last replay_window, in order
  int cloned_keyframe_ = -1;  // id of the VO keyframe whose pose the filter holds as its clone
};

}  // namespace lander::estimation
