#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "autonomy/estimation/eskf.h"
#include "autonomy/estimation/stereo_vo.h"
#include "autonomy/msgs/baro_sample.h"
#include "autonomy/msgs/gps_fix.h"
#include "autonomy/msgs/imu_sample.h"
#include "autonomy/msgs/state_estimate.h"
#include "autonomy/msgs/stereo_frame.h"

namespace lander::estimation {

struct StateEstimatorOptions {
  EskfOptions eskf;
  StereoVoOptions vo;
  bool use_vo = true;           // fuse visual odometry when stereo frames arrive
  double initial_yaw = 0.0;     // rad, heading at launch (no compass on board)
  double alignment_time = 1.0;  // s at rest on the ground averaging the accelerometer
  // the VO covariance counts only image noise; this factor covers what it leaves out, above all
  // the depth error of the keyframe's points, which every frame against that keyframe shares.
  // measured over textured ground 10 m below (tests/estimation): the relative-pose error runs
  // about six times the image-noise sigma, along the rotation-translation ambiguity of a
  // distant, nearly planar scene
  double vo_covariance_scale = 36.0;

  std::string Validate() const;
};

// health of each aiding source, for telemetry and the mission's decisions
struct EstimatorHealth {
  bool aligned = false;        // the at-rest alignment finished
  double last_gps_fused = -1;  // s, sim time of the last fused fix (-1: never)
  double last_vo_fused = -1;   // s, sim time of the last fused VO pose (-1: never)
  VoStatus vo_status = VoStatus::kFailed;
  std::string vo_message;
};

// the on-board estimator: at-rest alignment, then the error-state EKF driven by the IMU and
// corrected by GPS, barometer and stereo VO. a VO pose is relative to its keyframe, whose pose
// the filter keeps as a stochastic clone, so the relative measurement is fused consistently.
class StateEstimator {
 public:
  // start_p_W: launch position in W (m), the origin unless the launch point is elsewhere
  StateEstimator(const StateEstimatorOptions& options, const Eigen::Vector3d& start_p_W);

  // starts from a known state instead of the at-rest alignment (a scenario that starts in the
  // air, or a hand-over from another estimator)
  void Initialize(double t, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                  const Eigen::Quaterniond& q_W_B);

  void OnImu(const msgs::ImuSample& imu);
  void OnGps(const msgs::GpsFix& fix);
  void OnBaro(const msgs::BaroSample& baro);
  // T_B_C of the frame places the camera on the body
  void OnStereo(const msgs::StereoFrame& frame);
  // a VO result of a frame taken at sim time t (s) by a camera at T_B_C on the body, from a
  // StereoVo run elsewhere (its own thread, or a recorded flight replayed): OnStereo is Track()
  // followed by this. a pose is fused only relative to the keyframe the filter has cloned
  void OnVo(double t, const VoResult& vo, const Eigen::Isometry3d& T_B_C);

  msgs::StateEstimate Estimate() const;
  const EstimatorHealth& health() const { return health_; }
  const Eskf& filter() const { return eskf_; }

 private:
  StateEstimatorOptions options_;
  Eigen::Vector3d start_p_W_;
  Eskf eskf_;
  StereoVo vo_;
  EstimatorHealth health_;
  // alignment: running mean of the specific force while at rest
  Eigen::Vector3d force_sum_B_ = Eigen::Vector3d::Zero();
  int force_count_ = 0;
  std::optional<double> first_imu_t_;  // s
  int cloned_keyframe_ = -1;  // id of the VO keyframe whose pose the filter holds as its clone
};

}  // namespace lander::estimation
