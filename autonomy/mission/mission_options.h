#pragma once

#include <Eigen/Core>
#include <string>

#include "autonomy/mission/energy_model.h"

namespace lander::mission {

// what the mission does when the survey path ends before any landing signal
enum class SurveyEndAction {
  kHold,        // hover at the end of the path, detection and mapping running, until a signal
  kLandAtBest,  // land at the best-scored site (trigger kSurveyComplete)
};

struct MissionOptions {
  // take off
  double takeoff_altitude = 3.0;    // m above launch, end of the vertical climb
  double climb_speed = 1.0;         // m/s, of the takeoff climb and of every vertical leg
  double arrival_tolerance = 0.5;   // m, how near a leg's end counts as arrived
  double alignment_timeout = 30.0;  // s from the first Step to wait for alignment, then kFailed

  // survey: a lawn-mower (boustrophedon) path over the rectangle, lanes along x_W
  Eigen::Vector2d survey_min_W = Eigen::Vector2d(-10.0, -10.0);  // m, south-west corner
  Eigen::Vector2d survey_max_W = Eigen::Vector2d(10.0, 10.0);    // m, north-east corner
  double survey_altitude = 10.0;                                 // m above launch
  double survey_speed = 0.5;      // m/s along the lanes, the paper's lawn-mower speed
  double lane_spacing = 5.0;      // m between lanes
  double transit_speed = 1.0;     // m/s, to the survey start and back to launch
  double max_acceleration = 0.5;  // m/s^2, of the survey and transit references' speed profile
  SurveyEndAction survey_end = SurveyEndAction::kHold;

  // the straight-line return to launch, flown when the planner finds no way back
  double descent_speed = 0.5;  // m/s, of its vertical descent onto the launch point
  // m, body origin above the ground with the vehicle on its feet: where that descent ends, and
  // how far below the estimate at the alignment the launch point lies (the vehicle's own idea
  // of where it started)
  double touchdown_height = 0.25;

  // landing signals
  double low_battery_threshold = 0.3;  // state of charge (0..1) below which the vehicle lands
  double comms_loss_timeout = 5.0;     // s with the link down before the comms-loss landing
  Eigen::Vector3d remote_station_W = Eigen::Vector3d::Zero();  // m, the operator's station

  // site choice and planning
  int max_site_attempts = 5;  // plans tried (over all sites) before giving up on sites
  // m: once a site's plan fails, the sites this close to it are not tried either. neighbours
  // share the obstacles that failed it (a roof's sites behind the same parapet), so the next
  // attempt goes somewhere else. 0: only the failed site itself
  double failed_site_radius = 2.0;
  // m, the same when the plan failed on a blocked descent column: the obstacle is beside that
  // spot, and a site this much farther from it clears it by as much. 0: only the failed site
  double blocked_descent_radius = 0.3;
  // m: a site whose plan failed on unseen space alone (LandingPlan::unseen: the camera looks down,
  // so the air level with and above it stays unknown, and a hover point over a high top lies
  // there) is looked at from this high above it, or from the present altitude if that is
  // higher: straight up, then across. its rays then cross the hover points and the descent
  // column, and the site is chosen again. once per failed_site_radius, and never on an
  // unhealthy estimate; 0: never look
  double site_look_height = 8.0;
  double site_look_dwell = 2.0;  // s held there for the map to take in the new views, >= 0
  EnergyModelOptions energy;     // the low-battery ranking
  // deg: the steepest site the vehicle lands on (its slope: the cluster's mean normal). the
  // detector's theta_th (the paper's 15 deg) bounds what a footprint may be, not what the landing
  // gear stands on: a vehicle on a 12 deg slab rests tilted 12 deg, past the 10 deg at which it
  // counts as tipped (success.max_tilt_deg). 8: 2 deg under that for the slope estimate's error and
  // the feet settling on an uneven top
  double max_site_slope_deg = 8.0;  // (0, 90]
  // m: a site with a drop beside it is never chosen: at least edge_min_area of the mapped surface
  // within edge_clearance of it lies more than edge_drop below it (a roof's edge, or a slab of
  // debris lying across it). a vehicle resting there has its rotors over the drop, and the slab
  // may overhang it. 0: no edge check (the default until its effect on the hard suite is
  // measured)
  double edge_clearance = 0.0;  // m, >= 0
  double edge_drop = 1.5;       // m, > 0
  double edge_min_area = 0.04;  // m^2, > 0: four 0.1 m cells, so a stray point makes no edge

  // a designated structure (OperatorCommand::kLandOnStructure): the vehicle flies a lawn mower
  // over the designated circle at the survey altitude, its lanes this far inside the circle's
  // edge (the camera sees beyond its path), at least over a 2 m square
  double structure_survey_margin = 4.0;  // m, >= 0
  // then it ranks the sites inside the circle by their height above the street round it (the
  // structure's top first), in bands this tall; within a band by the detector's score, then by
  // the distance from the circle's centre
  double structure_height_band = 0.5;  // m, > 0
  // the street's height: the lower quartile of the mapped surface on a ring this wide outside
  // the circle (the services' ground_height); the lowest site near it when the map has none
  double structure_ground_ring = 4.0;  // m, > 0

  // unhealthy estimate
  double unhealthy_hover_time = 3.0;  // s of hover once the estimate goes unhealthy
  // m, horizontal: sites farther than this are out of reach on a dead-reckoned estimate
  double unhealthy_max_distance = 10.0;

  std::string Validate() const;  // "" or "survey_speed = -1: must be > 0"
};

}  // namespace lander::mission
