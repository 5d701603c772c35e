#pragma once

#include <Eigen/Core>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "autonomy/control/position_controller.h"
#include "autonomy/estimation/state_estimator.h"
#include "autonomy/mapping/occupancy_map.h"
#include "autonomy/mapping/surface_map.h"
#include "autonomy/mapping/tsdf_map.h"
#include "autonomy/mission/mission.h"
#include "autonomy/msgs/attitude_thrust_setpoint.h"
#include "autonomy/msgs/baro_sample.h"
#include "autonomy/msgs/battery_status.h"
#include "autonomy/msgs/gps_fix.h"
#include "autonomy/msgs/imu_sample.h"
#include "autonomy/msgs/link_status.h"
#include "autonomy/msgs/mag_sample.h"
#include "autonomy/msgs/state_estimate.h"
#include "autonomy/msgs/stereo_frame.h"
#include "autonomy/onboard/delayed_process.h"
#include "autonomy/onboard/onboard_options.h"
#include "autonomy/perception/site_pipeline.h"
#include "autonomy/planning/surface_patch.h"

namespace lander::onboard {

// what the vehicle would radio down, refreshed by every Update
struct Telemetry {
  double t = 0.0;  // s, sim time of the last Update
  msgs::StateEstimate estimate;
  bool estimator_aligned = false;
  mission::MissionState state = mission::MissionState::kIdle;
  mission::LandingTrigger trigger = mission::LandingTrigger::kNone;
  std::vector<perception::LandingSite> sites;  // the current sparse sites
  std::optional<int> chosen_site_id;           // nullopt until chosen (and for return to launch)
  Eigen::Vector3d chosen_site_W = Eigen::Vector3d::Constant(
      std::numeric_limits<double>::quiet_NaN());  // m, the landing target; NaN until chosen
  double touchdown_time = std::numeric_limits<double>::quiet_NaN();  // s, NaN until landed
  control::ControlMode control_mode = control::ControlMode::kIdle;
  control::ControlStatus control_status = control::ControlStatus::kOk;
  msgs::AttitudeThrustSetpoint setpoint;  // the last one returned
  double state_of_charge = 1.0;           // of the last battery report
  bool link_connected = true;             // of the last link report
  int frames = 0;                         // stereo frames received
  int detector_frames_taken = 0;          // frames the detector started on
  int detector_calls = 0;                 // detector outputs delivered
  int map_insertions = 0;                 // delivered
  int mesh_integrations = 0;
  // frames a process was due to take but could not, still busy with an earlier one
  int detector_frames_dropped = 0;
  int vo_frames_dropped = 0;
  int map_frames_dropped = 0;
};

// the detector frame that chose the landing site, kept for the paper's figure 5 (and the frame
// of each site the mission tried and gave up on)
struct ChoosingFrame {
  perception::PipelineResult result;  // layers only with perception.{paper,px4}.keep_layers
  cv::Mat depth;                      // the depth image the detector saw (CV_32F, m)
  cv::Mat left;                       // the left image
  msgs::CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();  // estimated camera pose
  double t = 0.0;                                           // s, capture time
  int frame = 0;     // the detector frame number (LandingSite::frame refers to it)
  int site_id = -1;  // the site it was kept for
};

// per detector call timing (wall and thread CPU, ms), in call order
struct DetectorTiming {
  std::vector<double> wall_ms;
  std::vector<double> cpu_ms;
  double MedianWallMs() const;  // NaN without calls
  double MedianCpuMs() const;
};

// the whole on-board stack: sensor messages in, setpoints and telemetry out. it owns the
// estimator, the site pipeline, the OctoMap, the planner (through the mission) and the
// position controller.
class Onboard {
 public:
  // the vehicle knows where it is only from its sensors: the estimator aligns at rest from the
  // accelerometer, the compass, GPS and the barometer, and the mission's launch point is the
  // ground under that estimate. throws std::invalid_argument on invalid options
  explicit Onboard(const OnboardOptions& options);

  // every message first delivers the outputs of the processes (options.latency) due by its time
  void OnImu(const msgs::ImuSample& imu);
  void OnGps(const msgs::GpsFix& fix);
  void OnBaro(const msgs::BaroSample& baro);
  void OnMag(const msgs::MagSample& mag);
  void OnBattery(const msgs::BatteryStatus& battery);
  void OnLink(const msgs::LinkStatus& link);
  // VO always; detection and mapping at their rates (frame.depth is the depth image); each
  // process that is still busy with an earlier frame drops this one
  void OnStereo(const msgs::StereoFrame& frame);
  void OnOperator(const mission::OperatorCommand& command);  // the planned landing signal

  // one cycle at sim time t (s), at the setpoint rate (50 Hz): mission, then controller. the
  // setpoint is stamped with the time it reaches the autopilot, t + latency.mpc
  msgs::AttitudeThrustSetpoint Update(double t);

  const Telemetry& telemetry() const { return telemetry_; }
  const std::vector<mission::DecisionLogEntry>& decisions() const { return mission_.decisions(); }
  const mission::Mission& mission() const { return mission_; }
  // the detector frame that chose the site; nullopt until a site is chosen
  const std::optional<ChoosingFrame>& choosing_frame() const { return choosing_frame_; }
  // the frames of the sites tried and not landed on (a failed plan, or a choice replaced by a
  // later one), in the order they were given up; at most mission.max_site_attempts of them
  const std::vector<ChoosingFrame>& rejected_frames() const { return rejected_frames_; }
  const mapping::OccupancyMap& occupancy_map() const { return map_; }
  const octomap::OcTree& octree() const { return map_.tree(); }
  // the operator's TSDF mesh (empty when options.build_mesh is off); ExtractMesh() for the .glb
  const mapping::TsdfMap& mesh() const { return mesh_; }
  const mapping::SurfaceMap& surface() const { return surface_; }
  const estimation::StateEstimator& estimator() const { return estimator_; }
  const perception::SitePipeline& pipeline() const { return pipeline_; }
  const control::PositionController& controller() const { return controller_; }
  const DetectorTiming& detector_timing() const { return detector_timing_; }
  const OnboardOptions& options() const { return options_; }

 private:
  // delivers every process output due by t, in the order they fall due
  void Advance(double t);
  void Detect(const perception::FrameInput& input, const msgs::StereoFrame& frame);
  // a copy of the surface map's cells round a site, wide enough for the descent column
  std::shared_ptr<const planning::SurfacePatch> SurfaceRound(const Eigen::Vector3d& site_W) const;
  void KeepFrame(ChoosingFrame frame);
  // the kept frame that best shows site id (nullptr when none is kept)
  const ChoosingFrame* FrameOfSite(int id, const std::optional<Eigen::Vector3d>& site_W) const;
  void PickChoosingFrame();
  void KeepRejectedFrames();

  OnboardOptions options_;
  estimation::StateEstimator estimator_;
  perception::SitePipeline pipeline_;
  mapping::OccupancyMap map_;
  mapping::SurfaceMap surface_;
  mapping::TsdfMap mesh_;
  control::PositionController controller_;
  mission::Mission mission_;

  DelayedProcess vo_process_;
  DelayedProcess detector_process_;
  DelayedProcess mapping_process_;

  Telemetry telemetry_;
  DetectorTiming detector_timing_;
  std::vector<perception::LandingSite> sites_;
  double last_detection_t_ = -std::numeric_limits<double>::infinity();
  double last_mapping_t_ = -std::numeric_limits<double>::infinity();
  double last_mesh_t_ = -std::numeric_limits<double>::infinity();
  std::deque<ChoosingFrame> recent_frames_;
  std::optional<ChoosingFrame> choosing_frame_;
  std::optional<int> choosing_site_id_;
  std::vector<ChoosingFrame> rejected_frames_;
  std::set<int> tried_seen_;  // the mission's tried sites already looked at
};

}  // namespace lander::onboard
