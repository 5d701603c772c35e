#pragma once

#include <string>

#include "autonomy/control/controller_options.h"
#include "autonomy/estimation/state_estimator.h"
#include "autonomy/mapping/occupancy_map.h"
#include "autonomy/mapping/surface_map.h"
#include "autonomy/mapping/tsdf_map.h"
#include "autonomy/mission/mission_options.h"
#include "autonomy/perception/presets.h"
#include "autonomy/planning/landing_planner.h"

namespace lander::onboard {

// how often the expensive consumers of a stereo frame run (each frame still goes to the VO)
struct FrameRates {
  double detection_rate = 2.0;  // Hz, landing-site detector calls (0: every frame)
  double mapping_rate = 2.0;    // Hz, OctoMap insertions (0: every frame)
  // the detector runs only in these states' flight: survey and waiting for a site (the
  // vehicle's pose is good and it is high enough to see the ground)
  double min_detection_height = 1.0;  // m above launch; lower frames are not detected
  double mesh_rate = 1.0;             // Hz, TSDF mesh integrations (0: every frame)
  std::string Validate() const;
};

// what the run's artifacts keep (the paper's figure 5: the frame that chose the site)
struct ArtifactOptions {
  // detector frames kept in memory (with images and layers) to find the one that saw the
  // chosen site; each is a few MB at 640x480
  int frames_kept = 6;
  // keep the detector's costmaps of each frame (turns on the chosen detector's keep_layers)
  bool keep_layers = true;
  std::string Validate() const;
};

// how long each on-board process whose output the vehicle acts on takes, in simulated time: its
// output reaches the rest of the vehicle this long after its input's timestamp, and meanwhile
// the vehicle flies on the previous one (DelayedProcess). 0 delivers at once. the defaults are
// the paper's platform, a Jetson TX2 beside the DJI N1 (section IV-B)
struct LatencyOptions {
  // s per frame: the detector's total in the paper's Table I, 167.5 +- 61.4 ms per 640x480
  // frame (on an i7-8750H; the TX2 is no faster, so this is the least it takes there)
  double detector = 0.17;
  // s per frame: stereo ORB tracking, of the order of ORB-SLAM2's per-frame tracking time
  // (Mur-Artal and Tardos 2017) on an embedded GPU board; the filter fuses it at its own time
  double vo = 0.03;
  // s per depth image: OctoMap ray casting at 0.5 m over 20 m (Hornung et al. 2013); not in the
  // paper, of the order of what this insertion costs here (lander_bench Mapping/*) on a TX2 core
  double mapping = 0.1;
  // s per plan: RRT* on the OctoMap, line-of-sight pruning and the nonlinear minimum-snap time
  // allocation (Richter, Bry and Roy 2016); not in the paper, a half second on the TX2
  double planner = 0.5;
  // s per setpoint: the position MPC's solve and the link to the autopilot, a few ms for a
  // linear MPC of this size (Kamel, Burri and Siegwart 2017)
  double mpc = 0.005;

  std::string Validate() const;
};

struct OnboardOptions {
  estimation::StateEstimatorOptions estimation;
  perception::PerceptionOptions perception;  // the "sim" preset by default
  mapping::OccupancyMapOptions octomap;
  // the fine top surface the final descent is checked on, fed with the OctoMap's frames
  mapping::SurfaceMapOptions surface;
  FrameRates rates;
  planning::LandingPlannerOptions planning;
  control::ControllerOptions control;
  mission::MissionOptions mission;
  ArtifactOptions artifacts;
  LatencyOptions latency;
  double footprint_radius = 0.5;  // m, the vehicle's radius for the detector
  // the operator's mesh (TSDF at 0.1 m, paper section III-C), fused at rates.mesh_rate
  bool build_mesh = true;
  mapping::TsdfMapOptions mesh;

  std::string Validate() const;  // "" or the first error with its path, "mission.x = ..."
};

}  // namespace lander::onboard
