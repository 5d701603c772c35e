// a lawn-mower survey flown in the simulator over a rubble world, with the downward stereo pair
// rendered at its rate and run through stereo VO once. the vehicle is flown by the demo pilot on
// ground truth (test harness, not autonomy); what the estimator may see (IMU, baro, GPS, VO
// results of the rendered frames) is recorded in order, so several estimator configurations
// replay the same flight, and ground truth is recorded beside it for scoring only.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "autonomy/estimation/stereo_vo.h"
#include "autonomy/msgs/baro_sample.h"
#include "autonomy/msgs/gps_fix.h"
#include "autonomy/msgs/imu_sample.h"

namespace lander::estimation::testing {

struct SurveyOptions {
  std::string preset = "collapsed_block";  // worlds::Preset name of the rubble world
  uint64_t world_seed = 5;                 // seed of the generated world
  // m, side of the square world: the survey's view spans about 28 m x 28 m. the renderer draws
  // every triangle of the ground's heightfield, so a smaller, coarser one renders faster
  double world_size = 36.0;
  double ground_cell = 0.2;        // m, heightfield spacing (the preset's 0.1 m is 2.6x slower)
  uint64_t sim_seed = 11;          // seed of the simulator's sensor noise
  double altitude = 10.0;          // m above the launch point
  double survey_speed = 0.5;       // m/s along the lawn-mower legs (paper)
  double survey_duration = 120.0;  // s of lawn-mower flight
  double leg_length = 16.0;        // m, one lawn-mower leg along x_W
  double leg_spacing = 4.0;        // m between legs along y_W
  double climb_speed = 2.0;        // m/s of the vertical take-off
  double rest_time = 1.5;          // s on the ground before take-off (alignment)
  double hover_time = 2.0;         // s at altitude before the survey starts
  StereoVoOptions vo;
};

// one recorded event, in the order the simulator produced them
struct SurveyEvent {
  enum class Kind { kImu, kBaro, kGps, kVo } kind;
  msgs::ImuSample imu;
  msgs::BaroSample baro;
  msgs::GpsFix gps;
  VoResult vo;
  double t = 0.0;                // s, sim time of the event
  Eigen::Vector3d true_p_W;      // m, body origin (scoring only)
  Eigen::Isometry3d true_T_W_C;  // the left camera's true pose (kVo only, scoring only)
};

struct SurveyFlight {
  std::vector<SurveyEvent> events;
  Eigen::Isometry3d T_B_C = Eigen::Isometry3d::Identity();  // the rig on the body
  double survey_start = 0.0;  // s, sim time the lawn-mower flight began
  double survey_end = 0.0;    // s
  bool crashed = false;       // the vehicle touched anything but with its feet
  int frames = 0;             // stereo frames rendered
  int render_failures = 0;    // frames the renderer could not draw
};

// flies the survey (throws on a bad world or options)
SurveyFlight FlySurvey(const SurveyOptions& options);

}  // namespace lander::estimation::testing
