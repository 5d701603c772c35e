// the rendered survey of a world: the vehicle's downward stereo rig along a survey, each frame
// given with the true pose of its left camera. posed: the vehicle placed by hand at each position,
// never stepped (what the detector and map tests look through); flown: the demo pilot flies the
// route in the simulator on ground truth and the rig renders at its rate (the estimator tests).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "render/stereo_rig.h"
#include "sim/simulator.h"
#include "sim/world_mjcf.h"
#include "tests/render/test_scene.h"
#include "worlds/generator.h"

namespace lander::test_support {

// a worlds/ preset, reseeded, and resized when asked
struct SurveyWorldSpec {
  std::string preset = "collapsed_block";  // worlds::Preset name
  uint64_t seed = 1;
  double size = 0.0;         // m, side of the square world; 0 keeps the preset's
  double ground_cell = 0.0;  // m, heightfield spacing; 0 keeps the preset's
};
worlds::World GenerateSurveyWorld(const SurveyWorldSpec& spec);

// one frame of a survey as rendered (its status says whether it did)
struct SurveyFrame {
  const render::StereoRenderResult& rendered;
  Eigen::Isometry3d T_W_C;  // the left camera's true pose
  double t = 0.0;           // s, the time it was rendered at
};
using FrameVisitor = std::function<void(const SurveyFrame&)>;

// what the maps keep of a frame
struct PosedFrame {
  cv::Mat depth, left;
  Eigen::Isometry3d T_W_C;
};

struct PosedSurveyOptions {
  render::StereoRigOptions rig;  // gt depth by default
  uint64_t rig_seed = 1;         // the rig's noise
  double frame_period = 0.0;     // s between the frames' render times
};

// renders scene's rig (the vehicle level, heading east, its left camera at each position)
// and visits every frame; a truth rig renders beside it when the rig's depth is not gt. throws when
// a ground-truth frame does not render
void RenderPosedSurvey(render::TestScene& scene,
                       const std::vector<Eigen::Vector3d>& left_camera_positions,
                       const PosedSurveyOptions& options, const FrameVisitor& visit);

struct FlownSurveyOptions {
  uint64_t sim_seed = 11;          // the simulator's sensor noise, and the rig's
  double altitude = 10.0;          // m above the launch point
  double survey_speed = 0.5;       // m/s along the route (paper)
  double survey_duration = 120.0;  // s of flight along the route
  double climb_speed = 2.0;        // m/s of the vertical take-off
  double rest_time = 1.5;          // s on the ground before take-off (alignment)
  double hover_time = 2.0;         // s at altitude before the survey starts
  render::StereoRigOptions rig;    // gt depth by default
};

struct FlownSurvey {
  Eigen::Isometry3d T_B_C = Eigen::Isometry3d::Identity();  // the rig on the body
  double survey_start = 0.0;                                // s, sim time the route began
  double survey_end = 0.0;                                  // s
  bool crashed = false;     // the vehicle touched anything but with its feet
  int frames = 0;           // stereo frames rendered
  int render_failures = 0;  // frames the renderer could not draw
};

// after each step, before its frame: the step's events and the truth
using StepVisitor = std::function<void(const sim::StepEvents&, const sim::VehicleTruth&)>;

// takes off straight up over the launch point, hovers, then flies route (the demo pilot on ground
// truth: a test harness, not autonomy) until survey_duration has passed; visits every step and
// every frame the camera was due. throws when the physics diverge
FlownSurvey FlySurvey(const sim::WorldMjcf& world, const std::vector<Eigen::Vector3d>& route,
                      const FlownSurveyOptions& options, const StepVisitor& step,
                      const FrameVisitor& visit);

}  // namespace lander::test_support
