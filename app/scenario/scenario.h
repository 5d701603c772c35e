#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "autonomy/onboard/onboard_options.h"
#include "render/stereo_rig.h"
#include "sim/sim_options.h"
#include "worlds/imported_mesh.h"
#include "worlds/mesh_import.h"
#include "worlds/world_spec.h"

namespace lander::scenario {

// one problem found while loading a scenario, at the place it was found
struct Diagnostic {
  std::string file;  // the scenario file, or "--set #N" for the N-th (1-based) override
  int line = 0;      // 1-based; 0 when the problem has no place in the file
  int column = 0;    // 1-based
  std::string message;

  // "FILE:LINE:COLUMN: message" (the form compilers use, so editors jump to it)
  std::string ToString() const;
};

// where the world comes from
struct WorldSource {
  enum class Kind { kPreset, kMesh, kMjcf };
  Kind kind = Kind::kPreset;
  std::string preset = "collapsed_block";  // kPreset: worlds::Preset name; kMesh: the ground's
  // kPreset: the preset with the file's overrides; kMesh: the flat ground around the mesh
  // (size, texture, seed); kMjcf: unused
  worlds::WorldSpec spec;

  // kMesh: the mesh file (absolute, resolved against the scenario file), how it is read and placed
  std::string mesh_path;
  worlds::MeshLoadOptions mesh_load;
  worlds::MeshPlacement mesh_placement;
  bool mesh_as_terrain = true;  // terrain (heightfield collision) or an object (convex pieces)

  // kMjcf: a MuJoCo document whose <asset> and <worldbody> children are the world (absolute path)
  std::string mjcf_path;
  // m, the ground-truth / scoring area in W (x, y); kPreset and kMesh take it from the world
  Eigen::AlignedBox2d mjcf_area{Eigen::Vector2d(-20, -20), Eigen::Vector2d(20, 20)};

  // kMesh, kMjcf: where the scenario names the file (no message), for the problems found when
  // the file itself is read
  Diagnostic named_at;
};

// which landing signal the scenario is about (the mission reacts to all of them on board)
enum class TriggerKind { kNone, kPlanned, kLowBattery, kCommsLoss };
const char* ToString(TriggerKind kind);

// which structure the operator designates (mission.trigger.target)
enum class TargetStructureKind {
  kNone,          // no structure: a site id or a point
  kBuilding,      // the index-th building from the launch point (0: the nearest)
  kPile,          // the debris pile nearest a point
  kAnyStructure,  // the structure of any kind nearest a point
};
const char* ToString(TargetStructureKind kind);

// a designated structure, and what the simulator resolved it into from the world's ground truth:
// the structure, and what a real operator would send the vehicle (a point and a radius)
struct StructureTarget {
  TargetStructureKind kind = TargetStructureKind::kNone;
  int index = 0;                                      // kBuilding, by distance from launch
  Eigen::Vector2d nearest = Eigen::Vector2d::Zero();  // m, W, kPile, kAnyStructure and kBuilding
  bool building_nearest = false;  // kBuilding: the building nearest `nearest`, not the index-th
  // resolved when the scenario is loaded (LoadScenario):
  int structure_id = -1;                               // worlds::Structure::id
  Eigen::Vector2d centre_W = Eigen::Vector2d::Zero();  // m, its enclosing circle's centre
  double ground_z = 0.0;                               // m, W z of the street round it
  double radius = 0.0;                                 // m, its footprint's enclosing circle
};

// the operator's planned landing signal; the sim side sends it (Onboard::OnOperator) at time_s
struct PlannedTrigger {
  double time_s = 60.0;              // s, sim time the operator sends the command
  std::optional<int> site_id;        // land at the detected site with this id ...
  Eigen::Vector3d point_W{0, 0, 0};  // ... or (no id) at the detected site nearest this point, m
  // ... or on this structure: the vehicle is sent its centre and radius only
  std::optional<StructureTarget> target;
};

// when a run counts as a success (issues #7, #14). the terrain thresholds are judged on ground
// truth under the vehicle's own footprint (sim::VehicleOptions::FootprintRadius), at rest
struct SuccessCriteria {
  double max_slope_deg = 15.0;         // deg, ground-truth plane fit under the footprint
  double max_roughness_m = 0.05;       // m, largest |residual| of the surface from that plane
  double max_protrusion_m = 0.05;      // m, largest height of anything above that plane
  double max_tilt_deg = 10.0;          // deg, vehicle tilt after the motors stop and settling
  double max_impact_speed_mps = 1.0;   // m/s, vertical speed at any foot contact of the landing
  double max_bounce_height_m = 0.05;   // m, lift-off of the feet after the first touchdown
  double max_touchdown_error_m = 1.0;  // m, horizontal distance from the landing target
  double time_limit_s = 300.0;         // s, sim time from start to motors off
  double settle_time_s = 2.0;          // s, after motors off before tilt is measured
  // the rest position must lie inside the designated structure's ground-truth footprint
  // (mission.trigger.target) and at least min_height_above_ground_m above the street round it
  bool on_target = false;
  double min_height_above_ground_m = 0.5;  // m

  std::string Validate() const;
};

// which artifacts `lander run` writes besides result.json
struct Outputs {
  bool costmaps = true;          // costmaps, decision map and sites overlay of the choosing frame
  bool map_png = true;           // top-down map: trajectory, sites, touchdown over the safety map
  bool octomap = true;           // the OctoMap as .bt
  bool mesh = true;              // the mesh as .glb
  bool telemetry_csv = true;     // telemetry.csv
  double telemetry_rate = 10.0;  // Hz, rows per second of telemetry.csv

  std::string Validate() const;
};

// a uniform range [min, max]; disabled when not given in the file
struct UniformRange {
  bool enabled = false;
  double min = 0.0;
  double max = 0.0;
};

// what an episode seed varies (issue #8). applied by ApplyRandomize from the episode seed, each
// quantity from its own named stream "randomize.<key>" (RandomStream), so adding a key never
// changes the draws of another
struct Randomize {
  bool world_seed = false;  // world.spec.seed := a draw (procedural worlds only)
  // sim.seed := the episode seed (imus, gps, baro, compass, wind gusts, image and depth noise)
  bool sensor_noise = true;
  double start_position = 0.0;      // m, start x and y each shifted uniformly in [-v, v]
  double start_yaw_deg = 0.0;       // deg, start yaw shifted uniformly in [-v, v]
  UniformRange wind_speed;          // m/s, horizontal mean wind speed
  UniformRange wind_direction_deg;  // deg, direction the wind blows towards, from east, CCW
  UniformRange initial_charge;      // 0..1, battery state of charge at start
  // s, every gps dropout, compass dropout and link loss window shifted in [-v, v]
  double fault_time = 0.0;
  double trigger_time = 0.0;  // s, the planned trigger time shifted in [-v, v]
  // deg, the compass's constant heading error: uniform in [-v, v], added to the file's
  double mag_heading_error_deg = 0.0;

  std::string Validate() const;
};

// test-only (Monte Carlo tests): makes `lander run` misbehave on purpose on the listed seeds
struct DebugFault {
  enum class Kind { kNone, kCrash, kHang };
  Kind kind = Kind::kNone;
  std::vector<uint64_t> seeds;  // the episode seeds it applies to; empty = every seed
  double at_s = 0.0;            // s, sim time it strikes

  bool AppliesTo(uint64_t seed) const;
};

// one scenario file, fully resolved into the options of every component
struct Scenario {
  std::string name;         // the file's `name:` (default: the file's stem)
  std::string description;  // free text
  std::string file;         // the scenario file as given
  uint64_t seed = 0;        // the effective seed: the episode seed, else the file's `seed:`

  WorldSource world;
  sim::SimOptions sim;              // vehicle, camera, sensors, faults, wind, start pose
  render::StereoRigOptions depth;   // depth mode (gt, gt_noise, stereo) and its models
  onboard::OnboardOptions onboard;  // estimation, detector, mapping, planning, control, mission
  TriggerKind trigger = TriggerKind::kPlanned;
  std::optional<PlannedTrigger> planned;  // set when trigger == kPlanned
  SuccessCriteria success;
  Outputs outputs;
  Randomize randomize;
  DebugFault debug;
};

struct LoadResult {
  std::optional<Scenario> scenario;     // set exactly when diagnostics is empty
  std::vector<Diagnostic> diagnostics;  // every problem found, in file order
  bool ok() const { return scenario.has_value(); }
};

// reads a scenario file (YAML, schema in scenarios/README.md), applies the "path=value"
// overrides to its tree (value is YAML: "4", "px4", "[1, 2]"), fills and validates every
// options struct. with a seed, that seed becomes Scenario::seed and the randomize: section is
// applied (ApplyRandomize). never throws; every problem is one diagnostic
LoadResult LoadScenario(const std::string& path, const std::vector<std::string>& set_overrides = {},
                        std::optional<uint64_t> seed = std::nullopt);

// the same from text in memory; `file` names it in diagnostics and resolves relative paths
LoadResult LoadScenarioText(const std::string& text, const std::string& file,
                            const std::vector<std::string>& set_overrides = {},
                            std::optional<uint64_t> seed = std::nullopt);

// sets scenario.seed = seed and draws what scenario.randomize declares from it (deterministic:
// same scenario and seed => same result)
void ApplyRandomize(Scenario& scenario, uint64_t seed);

}  // namespace lander::scenario
