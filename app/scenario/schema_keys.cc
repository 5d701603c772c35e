// every key of a scenario file: where it goes, its unit, range and meaning. scenarios/README.md
// is generated from this table (`lander validate --schema`), so the docs cannot drift from it.
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "app/scenario/convert.h"
#include "app/scenario/schema.h"
#include "autonomy/perception/presets.h"
#include "worlds/world_spec.h"

namespace lander::scenario {
namespace {

// the field as an expression on the draft: its text is the options path that Validate() errors
// are matched against, the lambda reaches it
#define F(expr) \
#expr, [](Draft & d) -> auto& { return d.expr; }

template <typename Get>
void Add(Schema& s, const std::string& path, const char* options_path, Get get,
         const std::string& unit, const std::string& range, const std::string& doc) {
  using T = std::remove_reference_t<decltype(get(std::declval<Draft&>()))>;
  Leaf leaf;
  leaf.path = path;
  leaf.options_path = options_path;
  leaf.type = TypeName(static_cast<T*>(nullptr));
  leaf.unit = unit;
  leaf.range = range;
  leaf.doc = doc;
  leaf.set = [get](const Value& v, Draft& d) {
    T x = get(d);
    std::string error = Convert(v, &x);
    if (error.empty()) get(d) = x;
    return error;
  };
  leaf.reset = [get](Draft& d, const Draft& base) { get(d) = get(const_cast<Draft&>(base)); };
  leaf.show = [get](const Draft& d) { return Show(get(const_cast<Draft&>(d))); };
  s.AddLeaf(std::move(leaf));
}

template <typename E, typename Get>
void AddEnum(Schema& s, const std::string& path, const char* options_path, Get get,
             const EnumNames<E>& names, const std::string& doc) {
  std::vector<std::string> words;
  std::string list;
  for (const auto& [word, e] : names) {
    words.push_back(word);
    list += (list.empty() ? "" : ", ") + word;
  }
  Leaf leaf;
  leaf.path = path;
  leaf.options_path = options_path;
  leaf.type = "one of " + list;
  leaf.doc = doc;
  leaf.set = [get, names, words](const Value& v, Draft& d) {
    size_t index = 0;
    std::string error = ConvertName(v, words, &index);
    if (error.empty()) get(d) = names[index].second;
    return error;
  };
  leaf.reset = [get](Draft& d, const Draft& base) { get(d) = get(const_cast<Draft&>(base)); };
  leaf.show = [get, names](const Draft& d) {
    for (const auto& [word, e] : names) {
      if (get(const_cast<Draft&>(d)) == e) return word;
    }
    return std::string("?");
  };
  s.AddLeaf(std::move(leaf));
}

void DeclareTop(Schema& s) {
  Add(s, "name", F(scenario.name), "", "", "short name; default: the file name without .yaml");
  Add(s, "description", F(scenario.description), "", "", "free text");
  Add(s, "seed", F(scenario.seed), "", "",
      "the scenario seed; every random stream of the run derives from it. `lander run --seed N` "
      "replaces it and applies `randomize:`");
}

void DeclareWorld(Schema& s) {
  s.AddSection("world",
               "the world: a procedural preset with overrides, an imported mesh, or an MJCF file. "
               "`world: rubble_field` is short for `world: {preset: rubble_field}`",
               "preset");
  // phase 0: the preset fills the whole spec before any override is applied
  {
    Leaf leaf;
    leaf.path = "world.preset";
    leaf.options_path = "scenario.world.preset";
    std::string list;
    for (const std::string& n : worlds::PresetNames()) list += (list.empty() ? "" : ", ") + n;
    leaf.type = "one of " + list;
    leaf.doc =
        "procedural world preset; the other world.* keys override its fields. default "
        "collapsed_block, flat_control under a mesh";
    leaf.phase = 0;
    leaf.set = [](const Value& v, Draft& d) {
      size_t index = 0;
      const std::vector<std::string> names = worlds::PresetNames();
      std::string error = ConvertName(v, names, &index);
      if (!error.empty()) return error;
      d.scenario.world.preset = names[index];
      d.scenario.world.spec = worlds::Preset(names[index]);
      return std::string();
    };
    leaf.reset = [](Draft& d, const Draft& base) { d.scenario.world = base.scenario.world; };
    leaf.show = [](const Draft& d) { return d.scenario.world.preset; };
    s.AddLeaf(std::move(leaf));
  }
  Add(s, "world.mesh.file", F(mesh_file), "", "existing file",
      "import this mesh (obj, ply, stl, gltf/glb, 3ds, ... anything assimp reads), relative to "
      "the scenario file; the world is then flat ground (world.size_x/size_y) with the mesh");
  Add(s, "world.mesh.scale", F(scenario.world.mesh_load.scale), "m per file unit", "> 0",
      "scale of the mesh file");
  Add(s, "world.mesh.y_up", F(scenario.world.mesh_load.y_up), "", "",
      "the file is +y up (many obj files): turn it to +z");
  Add(s, "world.mesh.as_terrain", F(scenario.world.mesh_as_terrain), "", "",
      "true: the mesh is terrain (heightfield collision from its top surface); false: an object "
      "on the ground (convex pieces)");
  Add(s, "world.mesh.position", F(scenario.world.mesh_placement.position), "m", "finite",
      "W position of the mesh's origin");
  Add(s, "world.mesh.yaw", F(scenario.world.mesh_placement.yaw), "rad", "finite",
      "turn of the mesh about z");
  Add(s, "world.mesh.terrain_cell", F(scenario.world.mesh_placement.terrain_cell), "m", "> 0",
      "heightfield spacing of terrain collision");
  Add(s, "world.mesh.piece_size", F(scenario.world.mesh_placement.piece_size), "m", "> 0",
      "cube side of an object's convex decomposition");
  Add(s, "world.mesh.piece_thickness", F(scenario.world.mesh_placement.piece_thickness), "m", "> 0",
      "thickness given to open surfaces' pieces");
  Add(s, "world.mesh.max_extent", F(scenario.world.mesh_load.max_extent), "m", "> 0",
      "a larger mesh is taken for a broken file");
  Add(s, "world.mjcf.file", F(mjcf_file), "", "existing file",
      "a MuJoCo MJCF document whose `<asset>`, `<worldbody>` and `<contact>` children are the "
      "world, relative "
      "to "
      "the scenario file (the vehicle is added to it)");
  Add(s, "world.mjcf.area_min", F(scenario.world.mjcf_area.min()), "m", "< area_max",
      "south-west corner (x, y) of the area scored and mapped as ground truth");
  Add(s, "world.mjcf.area_max", F(scenario.world.mjcf_area.max()), "m", "> area_min",
      "north-east corner (x, y) of that area");

  Add(s, "world.seed", F(scenario.world.spec.seed), "", "", "seed of the world's random draws");
  Add(s, "world.size_x", F(scenario.world.spec.size_x), "m", "> 0", "extent along x (east)");
  Add(s, "world.size_y", F(scenario.world.spec.size_y), "m", "> 0", "extent along y (north)");
  Add(s, "world.launch_pad_radius", F(scenario.world.spec.launch_pad_radius), "m", ">= 0",
      "flat and empty around the origin (the launch point)");
  Add(s, "world.ground_cell", F(scenario.world.spec.ground_cell), "m", "> 0",
      "heightfield sample spacing");
  Add(s, "world.ground_roughness", F(scenario.world.spec.ground_roughness), "m", ">= 0",
      "amplitude of the fine ground noise");
  Add(s, "world.mound_density", F(scenario.world.spec.mound_density), "1/(100 m^2)", ">= 0",
      "rubble mounds per 100 m^2");
  Add(s, "world.mound_height_max", F(scenario.world.spec.mound_height_max), "m", ">= 0",
      "tallest mound");
  Add(s, "world.mound_radius_min", F(scenario.world.spec.mound_radius_min), "m", "> 0",
      "mound footprint radius range");
  Add(s, "world.mound_radius_max", F(scenario.world.spec.mound_radius_max), "m",
      ">= mound_radius_min", "");
  Add(s, "world.building_count", F(scenario.world.spec.building_count), "", "-1 or 0..5000",
      "collapsed buildings; -1 (the presets'): building_density times the area");
  Add(s, "world.building_density", F(scenario.world.spec.building_density), "1/ha", "0..400",
      "buildings per hectare when building_count is -1 (collapsed_block: 16.7, 6 in 60 m x 60 m); "
      "one that finds no free place is left out");
  Add(s, "world.building_size_min", F(scenario.world.spec.building_size_min), "m", "> 0",
      "footprint side range");
  Add(s, "world.building_size_max", F(scenario.world.spec.building_size_max), "m",
      ">= building_size_min", "");
  Add(s, "world.slab_count_max", F(scenario.world.spec.slab_count_max), "", ">= 1",
      "pancaked slabs per building");
  Add(s, "world.slab_thickness", F(scenario.world.spec.slab_thickness), "m", "> 0", "");
  Add(s, "world.slab_tilt_min_deg", F(scenario.world.spec.slab_tilt_min_deg), "deg", ">= 0",
      "slab tilt range: flat slabs are the real landing sites");
  Add(s, "world.slab_tilt_max_deg", F(scenario.world.spec.slab_tilt_max_deg), "deg",
      ">= slab_tilt_min_deg", "");
  Add(s, "world.flat_slab_fraction", F(scenario.world.spec.flat_slab_fraction), "", "0..1",
      "share of top slabs that lie flat");
  Add(s, "world.wall_height_max", F(scenario.world.spec.wall_height_max), "m", ">= 0",
      "tallest standing wall remain");
  Add(s, "world.wall_thickness", F(scenario.world.spec.wall_thickness), "m", "> 0", "");
  Add(s, "world.storey_height", F(scenario.world.spec.storey_height), "m", "0..5",
      "crushed storeys: column stumps keep each pancaked slab this far above what is below it "
      "(0: the slabs lie on each other)");
  Add(s, "world.slab_debris_density", F(scenario.world.spec.slab_debris_density), "1/(100 m^2)",
      "0..500", "debris pieces (up to 1 m) per 100 m^2 of a collapsed building's top slab");
  Add(s, "world.building_standing_fraction", F(scenario.world.spec.building_standing_fraction), "",
      "0..1", "share of buildings still standing: a flat roof with parapets and debris on it");
  Add(s, "world.roof_height_min", F(scenario.world.spec.roof_height_min), "m", "1..50",
      "roof height range of a standing building, above the ground");
  Add(s, "world.roof_height_max", F(scenario.world.spec.roof_height_max), "m",
      ">= roof_height_min, <= 50", "");
  Add(s, "world.parapet_height_min", F(scenario.world.spec.parapet_height_min), "m", "0..5",
      "parapet height range above the roof, per side (a side may have fallen)");
  Add(s, "world.parapet_height_max", F(scenario.world.spec.parapet_height_max), "m",
      ">= parapet_height_min, <= 5", "");
  Add(s, "world.roof_debris_density", F(scenario.world.spec.roof_debris_density), "1/(100 m^2)",
      "0..500", "debris pieces per 100 m^2 of a standing building's roof");
  Add(s, "world.debris_density", F(scenario.world.spec.debris_density), "1/(100 m^2)", ">= 0",
      "debris pieces per 100 m^2");
  Add(s, "world.debris_size_min", F(scenario.world.spec.debris_size_min), "m", "> 0",
      "debris piece size range (longest side)");
  Add(s, "world.debris_size_max", F(scenario.world.spec.debris_size_max), "m", ">= debris_size_min",
      "");
  Add(s, "world.debris_clustering", F(scenario.world.spec.debris_clustering), "", "0..1",
      "share of pieces heaped into piles");
  Add(s, "world.debris_pile_density", F(scenario.world.spec.debris_pile_density), "1/(100 m^2)",
      ">= 0", "extra piles beside those at buildings");
  Add(s, "world.debris_pile_radius", F(scenario.world.spec.debris_pile_radius), "m", "> 0",
      "spread of a pile");
  Add(s, "world.pile_count", F(scenario.world.spec.pile_count), "", "-1 or 0..200",
      "large heaps of slabs, blocks and fine debris; -1 (the presets'): pile_density times the "
      "area");
  Add(s, "world.pile_density", F(scenario.world.spec.pile_density), "1/ha", "0..100",
      "heaps per hectare when pile_count is -1 (debris_pile: 5.6, 2 in 60 m x 60 m)");
  Add(s, "world.pile_size_min", F(scenario.world.spec.pile_size_min), "m", "2..100",
      "heap diameter range");
  Add(s, "world.pile_size_max", F(scenario.world.spec.pile_size_max), "m",
      ">= pile_size_min, <= area side - 2 launch_pad_radius - 4", "");
  Add(s, "world.pile_height_min", F(scenario.world.spec.pile_height_min), "m", "0.1..20",
      "height range of a heap's core above the street");
  Add(s, "world.pile_height_max", F(scenario.world.spec.pile_height_max), "m",
      ">= pile_height_min, <= 20", "");
  Add(s, "world.pile_slab_density", F(scenario.world.spec.pile_slab_density), "1/(100 m^2)",
      "0..1000", "slabs per 100 m^2 of heap; the nearly level ones are the landing patches");
  Add(s, "world.pile_slab_size_min", F(scenario.world.spec.pile_slab_size_min), "m", "0.2..10",
      "slab size range (longest side)");
  Add(s, "world.pile_slab_size_max", F(scenario.world.spec.pile_slab_size_max), "m",
      ">= pile_slab_size_min, <= 10", "");
  Add(s, "world.pile_level_fraction", F(scenario.world.spec.pile_level_fraction), "", "0..1",
      "share of the slabs that come to rest within 2 deg of level");
  Add(s, "world.pile_slab_tilt_min_deg", F(scenario.world.spec.pile_slab_tilt_min_deg), "deg",
      "0..80", "tilt range of the other slabs");
  Add(s, "world.pile_slab_tilt_max_deg", F(scenario.world.spec.pile_slab_tilt_max_deg), "deg",
      ">= pile_slab_tilt_min_deg, <= 80", "");
  Add(s, "world.pile_block_density", F(scenario.world.spec.pile_block_density), "1/(100 m^2)",
      "0..1000", "chipped blocks per 100 m^2 of heap");
  Add(s, "world.pile_block_size_min", F(scenario.world.spec.pile_block_size_min), "m", "0.05..5",
      "block size range (longest side)");
  Add(s, "world.pile_block_size_max", F(scenario.world.spec.pile_block_size_max), "m",
      ">= pile_block_size_min, <= 5", "");
  Add(s, "world.pile_fine_density", F(scenario.world.spec.pile_fine_density), "1/(100 m^2)",
      "0..1000", "fine debris pieces per 100 m^2 of heap, dropped last (onto the slabs too)");
  Add(s, "world.pile_fine_size_min", F(scenario.world.spec.pile_fine_size_min), "m", "0.02..2",
      "fine debris size range (longest side)");
  Add(s, "world.pile_fine_size_max", F(scenario.world.spec.pile_fine_size_max), "m",
      ">= pile_fine_size_min, <= 2", "");
  Add(s, "world.car_count", F(scenario.world.spec.car_count), "", "-1 or 0..20000",
      "cars, many overturned; -1 (the presets'): car_density times the area");
  Add(s, "world.car_density", F(scenario.world.spec.car_density), "1/ha", "0..1000",
      "cars per hectare when car_count is -1");
  Add(s, "world.car_overturned_fraction", F(scenario.world.spec.car_overturned_fraction), "",
      "0..1", "");
  Add(s, "world.tree_count", F(scenario.world.spec.tree_count), "", "-1 or 0..20000",
      "uprooted trees; -1 (the presets'): tree_density times the area");
  Add(s, "world.tree_density", F(scenario.world.spec.tree_density), "1/ha", "0..1000",
      "trees per hectare when tree_count is -1");
  Add(s, "world.pole_count", F(scenario.world.spec.pole_count), "", "-1 or 0..20000",
      "standing or leaning poles; -1 (the presets'): pole_density times the area");
  Add(s, "world.pole_density", F(scenario.world.spec.pole_density), "1/ha", "0..1000",
      "poles per hectare when pole_count is -1");
  Add(s, "world.broken_wall_count", F(scenario.world.spec.broken_wall_count), "", "-1 or 0..20000",
      "free-standing broken walls; -1 (the presets'): broken_wall_density times "
      "the area");
  Add(s, "world.broken_wall_density", F(scenario.world.spec.broken_wall_density), "1/ha", "0..1000",
      "broken walls per hectare when broken_wall_count is -1");
  Add(s, "world.texture_size", F(scenario.world.spec.texture_size), "px", "",
      "side of each square surface texture");
  Add(s, "world.texture_period", F(scenario.world.spec.texture_period), "m", "> 0",
      "one texture repeat on the surface");
}

void DeclareVehicle(Schema& s) {
  s.AddSection("vehicle", "the airframe (sim::VehicleOptions) and where it starts");
  Add(s, "vehicle.start.position", F(scenario.sim.start.p_W), "m", "finite",
      "W position the feet rest at, at t = 0 (launch is the origin); the vehicle is not told it "
      "(GPS says)");
  Add(s, "vehicle.start.yaw", F(scenario.sim.start.yaw), "rad", "finite",
      "heading of x_B from east, CCW; the vehicle is not told it (its compass says)");
  Add(s, "vehicle.mass", F(scenario.sim.vehicle.mass), "kg", "> 0",
      "with battery; the on-board controller and energy model use it unless control.mass / "
      "mission.energy.mass are given");
  Add(s, "vehicle.arm_length", F(scenario.sim.vehicle.arm_length), "m", "> 0",
      "body centre to rotor axis");
  Add(s, "vehicle.inertia", F(scenario.sim.vehicle.inertia), "kg m^2", "> 0, triangle inequality",
      "principal moments about x, y, z (FLU)");
  Add(s, "vehicle.thrust_min", F(scenario.sim.vehicle.thrust_min), "N", ">= 0",
      "per rotor while armed (idle)");
  Add(s, "vehicle.thrust_max", F(scenario.sim.vehicle.thrust_max), "N", "> thrust_min",
      "per rotor; four must lift more than the weight");
  Add(s, "vehicle.motor_time_constant", F(scenario.sim.vehicle.motor_time_constant), "s", "> 0",
      "first-order lag from command to thrust");
  Add(s, "vehicle.yaw_moment_coefficient", F(scenario.sim.vehicle.yaw_moment_coefficient), "m",
      ">= 0", "rotor reaction torque per newton of thrust");
  Add(s, "vehicle.rotor_radius", F(scenario.sim.vehicle.rotor_radius), "m", "> 0", "");
  Add(s, "vehicle.drag_linear", F(scenario.sim.vehicle.drag_linear), "N/(m/s)", ">= 0",
      "translational drag against the air-relative velocity");
  Add(s, "vehicle.drag_quadratic", F(scenario.sim.vehicle.drag_quadratic), "N/(m/s)^2", ">= 0", "");
  Add(s, "vehicle.gear_height", F(scenario.sim.vehicle.gear_height), "m", "> 0.05 + foot_radius",
      "body origin above the bottom of the feet");
  Add(s, "vehicle.gear_half_span", F(scenario.sim.vehicle.gear_half_span), "m", "> 0",
      "feet at (±span, ±span)");
  Add(s, "vehicle.foot_radius", F(scenario.sim.vehicle.foot_radius), "m", "> 0", "");
  Add(s, "vehicle.foot_friction", F(scenario.sim.vehicle.foot_friction), "", "> 0",
      "sliding friction coefficient of the feet");

  s.AddSection("simulation", "the simulator's rates and buffers");
  Add(s, "simulation.physics_rate", F(scenario.sim.physics_rate), "Hz", "> 0, >= sensor rates",
      "MuJoCo steps per second");
  Add(s, "simulation.setpoint_rate", F(scenario.sim.setpoint_rate), "Hz", "(0, 100]",
      "how often the on-board stack is asked for a setpoint");
  Add(s, "simulation.max_contacts", F(scenario.sim.max_contacts), "", ">= 1",
      "contacts the physics holds per step; an overflow drops contacts and makes the run an error "
      "(`contacts_dropped`)");

  s.AddSection("flight_controller", "the vehicle's own attitude/rate controller");
  Add(s, "flight_controller.attitude_gain", F(scenario.sim.flight_controller.attitude_gain), "1/s",
      "> 0", "rate demand per attitude error (roll, pitch, yaw)");
  Add(s, "flight_controller.rate_gain", F(scenario.sim.flight_controller.rate_gain), "1/s", "> 0",
      "angular acceleration demand per rate error");
  Add(s, "flight_controller.rate_integral_gain",
      F(scenario.sim.flight_controller.rate_integral_gain), "1/s^2", ">= 0", "");
  Add(s, "flight_controller.rate_integral_limit",
      F(scenario.sim.flight_controller.rate_integral_limit), "rad/s^2", ">= 0", "anti-windup");
  Add(s, "flight_controller.max_rate", F(scenario.sim.flight_controller.max_rate), "rad/s", "> 0",
      "bound on the rate demand");
  const std::string a = "flight_controller.attitude_filter.";
  Add(s, a + "accel_gain", F(scenario.sim.flight_controller.attitude_filter.accel_gain), "1/s",
      ">= 0",
      "the autopilot's Mahony filter (on its own imu, sensors.imu's noise): pull towards the "
      "accelerometer's up");
  Add(s, a + "accel_bias_gain", F(scenario.sim.flight_controller.attitude_filter.accel_bias_gain),
      "1/s^2", ">= 0", "gyro-bias learning from the accelerometer");
  Add(s, a + "mag_gain", F(scenario.sim.flight_controller.attitude_filter.mag_gain), "1/s", ">= 0",
      "pull of the heading towards the compass");
  Add(s, a + "mag_bias_gain", F(scenario.sim.flight_controller.attitude_filter.mag_bias_gain),
      "1/s^2", ">= 0", "z-gyro-bias learning from the compass");
  Add(s, a + "accel_gate", F(scenario.sim.flight_controller.attitude_filter.accel_gate), "", "> 0",
      "the accelerometer counts less the farther its norm is from g, nothing beyond this share of "
      "g");
  Add(s, a + "preflight_time", F(scenario.sim.flight_controller.attitude_filter.preflight_time),
      "s", "> 0",
      "calibration at rest before t = 0: levelling, gyro bias and heading from the sensors' means");

  s.AddSection("camera", "the downward stereo rig (sim::StereoCameraOptions)");
  Add(s, "camera.baseline", F(scenario.sim.camera.baseline), "m", "> 0", "between optical centres");
  Add(s, "camera.drop", F(scenario.sim.camera.drop), "m", "> 0, above the feet",
      "optical centres below the body origin");
  Add(s, "camera.width", F(scenario.sim.camera.width), "px", "16..4096", "");
  Add(s, "camera.height", F(scenario.sim.camera.height), "px", "16..4096", "");
  Add(s, "camera.fovy_deg", F(scenario.sim.camera.fovy_deg), "deg", "(0, 170)",
      "vertical field of view");
  Add(s, "camera.rate", F(scenario.sim.camera.rate), "Hz", "> 0", "stereo frames per second");
  Add(s, "camera.znear", F(scenario.sim.camera.znear), "m", "> 0", "depth buffer near clip");
  Add(s, "camera.zfar", F(scenario.sim.camera.zfar), "m", "> znear", "depth buffer far clip");

  s.AddSection("camera.noise",
               "the image sensors' photometric noise (render::ImageNoiseOptions), on every colour "
               "view before stereo matching and VO; the defaults are a ZED's order (about 2 DN at "
               "mid-grey)");
  const std::string n = "camera.noise.";
  Add(s, n + "enabled", F(scenario.depth.image_noise.enabled), "", "", "false: noise-free views");
  Add(s, n + "conversion_gain", F(scenario.depth.image_noise.conversion_gain), "DN/e-", ">= 0",
      "shot noise: DN per photo-electron at unit gain (variance = gain * conversion_gain * DN)");
  Add(s, n + "read_noise", F(scenario.depth.image_noise.read_noise), "DN", ">= 0",
      "1-sigma at unit gain (readout, dark current, quantisation)");
  Add(s, n + "auto_exposure", F(scenario.depth.image_noise.auto_exposure), "", "",
      "one analogue gain per frame for both views, bringing the left view's mean to target_mean "
      "(the noise grows with it)");
  Add(s, n + "target_mean", F(scenario.depth.image_noise.target_mean), "DN", "(0, 255]", "");
  Add(s, n + "min_gain", F(scenario.depth.image_noise.min_gain), "", "> 0", "");
  Add(s, n + "max_gain", F(scenario.depth.image_noise.max_gain), "", ">= min_gain", "");
}

void DeclareSensors(Schema& s) {
  s.AddSection("sensors", "sensor models and their noise");
  Add(s, "sensors.imu.rate", F(scenario.sim.imu.rate), "Hz", "> 0", "");
  Add(s, "sensors.imu.accel_noise_density", F(scenario.sim.imu.accel_noise_density),
      "m/s^2/sqrt(Hz)", ">= 0", "accelerometer white noise");
  Add(s, "sensors.imu.accel_bias_random_walk", F(scenario.sim.imu.accel_bias_random_walk),
      "m/s^3/sqrt(Hz)", ">= 0", "");
  Add(s, "sensors.imu.gyro_noise_density", F(scenario.sim.imu.gyro_noise_density), "rad/s/sqrt(Hz)",
      ">= 0", "gyro white noise");
  Add(s, "sensors.imu.gyro_bias_random_walk", F(scenario.sim.imu.gyro_bias_random_walk),
      "rad/s^2/sqrt(Hz)", ">= 0", "");
  Add(s, "sensors.imu.accel_bias_initial_sigma", F(scenario.sim.imu.accel_bias_initial_sigma),
      "m/s^2", ">= 0", "turn-on accelerometer bias, per axis 1-sigma");
  Add(s, "sensors.imu.gyro_bias_initial_sigma", F(scenario.sim.imu.gyro_bias_initial_sigma),
      "rad/s", ">= 0", "turn-on gyro bias, per axis 1-sigma");
  Add(s, "sensors.baro.rate", F(scenario.sim.baro.rate), "Hz", "> 0", "");
  Add(s, "sensors.baro.noise_sigma", F(scenario.sim.baro.noise_sigma), "m", ">= 0",
      "white noise per sample");
  Add(s, "sensors.baro.drift_random_walk", F(scenario.sim.baro.drift_random_walk), "m/sqrt(s)",
      ">= 0", "random walk of the offset");
  Add(s, "sensors.gps.rate", F(scenario.sim.gps.rate), "Hz", "> 0", "");
  Add(s, "sensors.gps.sigma_horizontal", F(scenario.sim.gps.sigma_horizontal), "m", ">= 0",
      "1-sigma white noise of east and north");
  Add(s, "sensors.gps.sigma_vertical", F(scenario.sim.gps.sigma_vertical), "m", ">= 0",
      "1-sigma white noise of up");
  Add(s, "sensors.mag.rate", F(scenario.sim.mag.rate), "Hz", "> 0",
      "compass reading rate (the autopilot and the on-board computer read the one compass)");
  Add(s, "sensors.mag.noise_sigma", F(scenario.sim.mag.noise_sigma), "uT", ">= 0",
      "1-sigma white noise per axis and reading");
  Add(s, "sensors.mag.heading_error_deg", F(scenario.sim.mag.heading_error_deg), "deg",
      "[-180, 180]",
      "constant heading error (declination, hard iron): headings from the compass are this much "
      "counter-clockwise of the truth");
  Add(s, "sensors.mag.field_strength", F(scenario.sim.mag.field_strength), "uT", "> 0",
      "the earth's field (the vehicle's field model knows it)");
  Add(s, "sensors.mag.inclination_deg", F(scenario.sim.mag.inclination_deg), "deg", "(-85, 85)",
      "dip of the field below the horizon");
  Add(s, "sensors.battery.rate", F(scenario.sim.battery.rate), "Hz", "> 0", "fuel gauge rate");
  Add(s, "sensors.battery.capacity", F(scenario.sim.battery.capacity), "Wh", "> 0",
      "usable energy of a full pack");
  Add(s, "sensors.battery.initial_charge", F(scenario.sim.battery.initial_state_of_charge), "",
      "0..1", "state of charge at the start, by energy");
  Add(s, "sensors.battery.cells", F(scenario.sim.battery.cells), "", ">= 1", "cells in series");
  Add(s, "sensors.battery.internal_resistance", F(scenario.sim.battery.internal_resistance), "ohm",
      ">= 0", "whole pack");
  Add(s, "sensors.battery.propulsion_efficiency", F(scenario.sim.battery.propulsion_efficiency), "",
      "(0, 1]", "figure of merit * motor * esc");
  Add(s, "sensors.battery.avionics_power", F(scenario.sim.battery.avionics_power), "W", ">= 0",
      "constant draw of everything but the rotors");
  Add(s, "sensors.link.rate", F(scenario.sim.link.rate), "Hz", "> 0", "link status report rate");

  s.AddSection("faults", "injected faults: sim-time windows [start, end) in s");
  Add(s, "faults.gps_dropouts", F(scenario.sim.gps.dropouts), "s", "end > start",
      "windows with no GPS fix");
  Add(s, "faults.comms_losses", F(scenario.sim.link.losses), "s", "end > start",
      "windows with the link to the operator down");
  Add(s, "faults.mag_dropouts", F(scenario.sim.mag.dropouts), "s", "end > start",
      "windows with no compass reading");

  s.AddSection("wind", "mean wind plus gusts. `--set wind.speed=4` sweeps it");
  Add(s, "wind.speed", F(wind_speed), "m/s", ">= 0", "horizontal mean wind speed");
  Add(s, "wind.direction_deg", F(wind_direction_deg), "deg", "finite",
      "direction the wind blows towards, from east, CCW (90: towards north)");
  Add(s, "wind.vertical", F(wind_vertical), "m/s", "finite", "vertical mean wind (up +)");
  Add(s, "wind.gust_intensity", F(scenario.sim.wind.gust_intensity), "", ">= 0",
      "per-axis gust 1-sigma / mean speed; calm air has no gusts");
  Add(s, "wind.gust_time_constant", F(scenario.sim.wind.gust_time_constant), "s", "> 0",
      "correlation time of the gusts");
}

void DeclareDepth(Schema& s) {
  s.AddSection("depth",
               "where the depth image of a stereo frame comes from. `depth: stereo` is short for "
               "`depth: {mode: stereo}`",
               "mode");
  AddEnum<render::DepthMode>(s, "depth.mode", F(scenario.depth.depth_mode),
                             {{"gt", render::DepthMode::kGroundTruth},
                              {"gt_noise", render::DepthMode::kGroundTruthNoise},
                              {"stereo", render::DepthMode::kStereo}},
                             "gt: the renderer's exact depth; gt_noise: plus axial noise growing "
                             "with depth^2; stereo: semi-global matching of the rendered pair");
  Add(s, "depth.d_min", F(scenario.depth.d_min), "m", "> 0", "nearest valid depth");
  Add(s, "depth.d_max", F(scenario.depth.d_max), "m", "> d_min", "farthest valid depth");
  Add(s, "depth.noise.sigma_base", F(scenario.depth.noise.sigma_base), "m", ">= 0",
      "gt_noise: sigma at z = z_offset");
  Add(s, "depth.noise.sigma_quadratic", F(scenario.depth.noise.sigma_quadratic), "1/m", ">= 0",
      "gt_noise: growth with (z - z_offset)^2");
  Add(s, "depth.noise.z_offset", F(scenario.depth.noise.z_offset), "m", ">= 0",
      "gt_noise: depth of the smallest noise");
  using M = render::StereoMatcherOptions::Mode;
  AddEnum<M>(s, "depth.matcher.mode", F(scenario.depth.matcher.mode),
             {{"sgbm", M::kSgbm}, {"hh", M::kHh}, {"sgbm_3way", M::kSgbm3Way}, {"hh4", M::kHh4}},
             "stereo: OpenCV StereoSGBM mode");
  Add(s, "depth.matcher.min_disparity", F(scenario.depth.matcher.min_disparity), "px", "", "");
  Add(s, "depth.matcher.num_disparities", F(scenario.depth.matcher.num_disparities), "px",
      "multiple of 16", "search range");
  Add(s, "depth.matcher.block_size", F(scenario.depth.matcher.block_size), "px", "odd",
      "side of the matched block");
  Add(s, "depth.matcher.p1", F(scenario.depth.matcher.p1), "", "", "smoothness penalty, 1 px");
  Add(s, "depth.matcher.p2", F(scenario.depth.matcher.p2), "", "> p1", "smoothness penalty, more");
  Add(s, "depth.matcher.uniqueness_ratio", F(scenario.depth.matcher.uniqueness_ratio), "%", "",
      "margin of the best match");
  Add(s, "depth.matcher.speckle_window_size", F(scenario.depth.matcher.speckle_window_size), "px",
      ">= 0", "smaller blobs are removed");
  Add(s, "depth.matcher.speckle_range", F(scenario.depth.matcher.speckle_range), "px", "", "");
  Add(s, "depth.render.shadows", F(scenario.depth.render.shadows), "", "", "colour views only");
  Add(s, "depth.render.reflections", F(scenario.depth.render.reflections), "", "", "");
  Add(s, "depth.render.skybox", F(scenario.depth.render.skybox), "", "", "");
}

void DeclareDetector(Schema& s) {
  s.AddSection("detector",
               "the landing-site detector (perception::PerceptionOptions). `detector: px4` is "
               "short for `detector: {kind: px4}`",
               "kind");
  using K = perception::DetectorKind;
  AddEnum<K>(s, "detector.kind", F(scenario.onboard.perception.detector),
             {{"paper", K::kPaper}, {"px4", K::kPx4}},
             "paper: the paper's detector (section III-B); px4: PX4's safe_landing_planner");
  {
    Leaf leaf;
    leaf.path = "detector.preset";
    leaf.options_path = "scenario.onboard.perception.preset";
    leaf.type = "one of sim, real";
    leaf.doc =
        "the paper's parameter table: sim (c = 0.05, 0.40, 0.40, 0.15, threshold 0.72) or real "
        "(c = 0.15, 0.35, 0.40, 0.10, threshold 0.70); the other detector.* keys override it";
    leaf.phase = 0;
    leaf.set = [](const Value& v, Draft& d) {
      size_t index = 0;
      const std::vector<std::string> names = {"sim", "real"};
      std::string error = ConvertName(v, names, &index);
      if (!error.empty()) return error;
      d.scenario.onboard.perception = *perception::Preset(names[index]);
      return std::string();
    };
    leaf.reset = [](Draft& d, const Draft& base) {
      d.scenario.onboard.perception = base.scenario.onboard.perception;
    };
    leaf.show = [](const Draft&) { return std::string("sim"); };
    s.AddLeaf(std::move(leaf));
  }
  Add(s, "detector.rate", F(scenario.onboard.rates.detection_rate), "Hz", ">= 0 (0: every frame)",
      "detector calls per second");
  Add(s, "detector.min_height", F(scenario.onboard.rates.min_detection_height), "m", ">= 0",
      "above launch; lower frames are not detected");
  Add(s, "detector.footprint_radius", F(scenario.onboard.footprint_radius), "m", "> 0",
      "the detector's own idea of the vehicle's radius (the grader uses the airframe's, never "
      "this)");
  const std::string p = "detector.paper.";
  Add(s, p + "min_depth", F(scenario.onboard.perception.paper.min_depth), "m", "> 0", "");
  Add(s, p + "max_depth", F(scenario.onboard.perception.paper.max_depth), "m", "> min_depth", "");
  Add(s, p + "weight_depth_accuracy", F(scenario.onboard.perception.paper.weight_depth_accuracy),
      "", "0..1, weights sum to 1", "c1 (eq. 7)");
  Add(s, p + "weight_flatness", F(scenario.onboard.perception.paper.weight_flatness), "", "0..1",
      "c2");
  Add(s, p + "weight_steepness", F(scenario.onboard.perception.paper.weight_steepness), "", "0..1",
      "c3");
  Add(s, p + "weight_energy", F(scenario.onboard.perception.paper.weight_energy), "", "0..1", "c4");
  Add(s, p + "threshold", F(scenario.onboard.perception.paper.threshold), "", "0..1",
      "on the final decision map");
  Add(s, p + "canny_low_step", F(scenario.onboard.perception.paper.canny_low_step), "m", "> 0",
      "flatness edges: depth step that continues an edge");
  Add(s, p + "canny_high_step", F(scenario.onboard.perception.paper.canny_high_step), "m",
      ">= canny_low_step", "depth step that starts an edge");
  Add(s, p + "steep_pixels_are_edges", F(scenario.onboard.perception.paper.steep_pixels_are_edges),
      "", "", "steeper than max_slope_deg counts as an edge for flatness");
  Add(s, p + "flatness_full_clearance",
      F(scenario.onboard.perception.paper.flatness_full_clearance), "footprint radii",
      "0 or [1, 100]",
      "J_FL is capped at this clearance from every edge before its per-frame normalisation, so "
      "open street in view does not push a pile's clear slabs below the threshold; 0: eq. 3");
  Add(s, p + "max_slope_deg", F(scenario.onboard.perception.paper.max_slope_deg), "deg", "(0, 90)",
      "theta_th");
  Add(s, p + "reject_steeper", F(scenario.onboard.perception.paper.reject_steeper), "", "",
      "a pixel steeper than theta_th is never a site");
  Add(s, p + "normal_window", F(scenario.onboard.perception.paper.normal_window), "px", "3, 5, 7",
      "");
  Add(s, p + "max_slope_noise_deg", F(scenario.onboard.perception.paper.max_slope_noise_deg), "deg",
      "[0, max_slope_deg)",
      "noisy depth: normals and edges on depth averaged until the slope noise is this small "
      "(at most over the footprint); 0: never");
  Add(s, p + "dense_cell_size", F(scenario.onboard.perception.paper.dense_cell_size), "m", "> 0",
      "");
  const std::string x = "detector.px4.";
  Add(s, x + "grid_size", F(scenario.onboard.perception.px4.grid_size), "m", "> 0", "");
  Add(s, x + "cell_size", F(scenario.onboard.perception.px4.cell_size), "m", "> 0", "");
  Add(s, x + "n_points_threshold", F(scenario.onboard.perception.px4.n_points_threshold), "",
      ">= 0", "");
  Add(s, x + "std_dev_threshold", F(scenario.onboard.perception.px4.std_dev_threshold), "m", ">= 0",
      "");
  Add(s, x + "smoothing_size", F(scenario.onboard.perception.px4.smoothing_size), "cells", ">= 0",
      "");
  Add(s, x + "mean_diff_threshold", F(scenario.onboard.perception.px4.mean_diff_threshold), "m",
      ">= 0", "");
  Add(s, x + "max_n_mean_diff_cells", F(scenario.onboard.perception.px4.max_n_mean_diff_cells), "",
      ">= 0", "");
  Add(s, x + "min_n_land_cells", F(scenario.onboard.perception.px4.min_n_land_cells), "", ">= 0",
      "");
  Add(s, x + "alpha", F(scenario.onboard.perception.px4.alpha), "", "0..1", "");
  Add(s, x + "can_land_threshold", F(scenario.onboard.perception.px4.can_land_threshold), "",
      "0..1", "");
  Add(s, x + "smoothing_land_cell", F(scenario.onboard.perception.px4.smoothing_land_cell), "cells",
      ">= 0", "");
  Add(s, x + "beta", F(scenario.onboard.perception.px4.beta), "", "0..1", "");
  Add(s, x + "warm_start", F(scenario.onboard.perception.px4.warm_start), "", "", "");
  Add(s, "detector.min_views", F(scenario.onboard.perception.sites.min_views), "", ">= 1",
      "a site is offered to the mission once its last min_views views (frames that judged it) "
      "all found it safe; a later view that finds it unsafe withdraws it until then");
  const std::string c = "detector.sites.";
  Add(s, c + "dedup_distance", F(scenario.onboard.perception.sites.dedup_distance), "m",
      "(0, cluster_distance]", "");
  Add(s, c + "cluster_distance", F(scenario.onboard.perception.sites.cluster_distance), "m", "> 0",
      "clustering, horizontal");
  Add(s, c + "cluster_dz", F(scenario.onboard.perception.sites.cluster_dz), "m", "> 0",
      "clustering, vertical");
  Add(s, c + "min_members", F(scenario.onboard.perception.sites.min_members), "", ">= 1", "");
}

void DeclareOnboard(Schema& s) {
  s.AddSection("estimation", "the on-board state estimator");
  Add(s, "estimation.use_vo", F(scenario.onboard.estimation.use_vo), "", "",
      "fuse stereo visual odometry");
  Add(s, "estimation.use_mag", F(scenario.onboard.estimation.use_mag), "", "",
      "fuse the compass heading in flight (the alignment always uses it)");
  Add(s, "estimation.alignment_time", F(scenario.onboard.estimation.alignment.time), "s", "> 0",
      "at rest on the ground averaging the accelerometer, compass, GPS and barometer");
  Add(s, "estimation.alignment_min_gps_fixes",
      F(scenario.onboard.estimation.alignment.min_gps_fixes), "", ">= 1",
      "valid fixes averaged for the start position");
  Add(s, "estimation.alignment_gps_timeout", F(scenario.onboard.estimation.alignment.gps_timeout),
      "s", ">= 0",
      "after alignment_time without those fixes: start at the launch point W's origin, GPS-less");
  Add(s, "estimation.mag_heading_sigma", F(scenario.onboard.estimation.eskf.mag_heading_sigma),
      "rad", "> 0", "1-sigma of one compass heading beyond its white noise");
  Add(s, "estimation.replay_window", F(scenario.onboard.estimation.replay_window), "s", ">= 0",
      "sensor history kept to fuse a late VO result at its own time (>= onboard.latency.vo)");
  Add(s, "estimation.vo_covariance_scale", F(scenario.onboard.estimation.vo_covariance_scale), "",
      "> 0", "");
  AddEnum<estimation::VoPointSource>(
      s, "estimation.vo_points", F(scenario.onboard.estimation.vo.point_source),
      {{"depth", estimation::VoPointSource::kDepthImage},
       {"row_search", estimation::VoPointSource::kRowSearch}},
      "where a VO keyframe's 3D points come from: depth: the depth image at each keypoint (the "
      "camera's depth, by depth.mode); row_search: a patch search along the row of the right "
      "image, which then is rendered too (a second render per frame)");

  s.AddSection("onboard.latency",
               "compute time in simulated time: each process's output reaches the vehicle this "
               "long after its input's timestamp, the vehicle flying on the previous output "
               "meanwhile; an input that comes while the process is busy is dropped and counted. "
               "0 restores instant computation. defaults: the paper's TX2 (detector: its Table I)");
  const std::string l = "onboard.latency.";
  Add(s, l + "detector", F(scenario.onboard.latency.detector), "s", ">= 0",
      "per detector frame (paper Table I: 167.5 ms)");
  Add(s, l + "vo", F(scenario.onboard.latency.vo), "s", ">= 0",
      "per stereo frame of visual odometry; fused at the frame's time");
  Add(s, l + "mapping", F(scenario.onboard.latency.mapping), "s", ">= 0", "per OctoMap insertion");
  Add(s, l + "planner", F(scenario.onboard.latency.planner), "s", ">= 0",
      "per landing plan (RRT* + minimum snap): the vehicle holds its hover meanwhile");
  Add(s, l + "mpc", F(scenario.onboard.latency.mpc), "s", ">= 0",
      "per setpoint, from the estimate to the autopilot");

  s.AddSection("mapping", "the on-board OctoMap");
  Add(s, "mapping.rate", F(scenario.onboard.rates.mapping_rate), "Hz", ">= 0 (0: every frame)",
      "OctoMap insertions per second");
  Add(s, "mapping.resolution", F(scenario.onboard.octomap.resolution), "m", "> 0", "leaf size");
  Add(s, "mapping.max_range", F(scenario.onboard.octomap.max_range), "m", "> min_range", "");
  Add(s, "mapping.min_range", F(scenario.onboard.octomap.min_range), "m", ">= 0", "");
  Add(s, "mapping.pixel_stride", F(scenario.onboard.octomap.pixel_stride), "px", ">= 1", "");
  Add(s, "mapping.surface_cell", F(scenario.onboard.surface.cell_size), "m", "> 0",
      "cell of the fine top surface the descent column is checked on");

  s.AddSection("planning", "RRT* + minimum-snap landing planner");
  Add(s, "planning.hover_height", F(scenario.onboard.planning.hover_height), "m", "> 0",
      "above the site: the lowest height the vertical descent may begin at (the lowest from "
      "which the descent is free in the OctoMap is taken)");
  Add(s, "planning.max_hover_height", F(scenario.onboard.planning.max_hover_height), "m",
      "hover_height..100", "above the site: the highest the vertical descent may begin at");
  Add(s, "planning.descent_margin", F(scenario.onboard.planning.collision.descent_margin), "m",
      "0..safety margin (0.3)",
      "clearance beyond the vehicle's radius round the vertical descent column");
  Add(s, "planning.descent_ground_clearance",
      F(scenario.onboard.planning.collision.descent_ground_clearance), "m", ">= 0",
      "on the fine surface map, what stands at most this far above the site in the descent "
      "column passes under the airframe");
  Add(s, "planning.touchdown_height", F(scenario.onboard.planning.touchdown_height), "m", "> 0",
      "body origin above the site at the end");
  Add(s, "planning.descent_speed", F(scenario.onboard.planning.descent_speed), "m/s", "> 0", "");

  s.AddSection("control", "the on-board position MPC and landing");
  Add(s, "control.mass", F(scenario.onboard.control.mass), "kg", "> 0",
      "the controller's model; default vehicle.mass");
  Add(s, "control.max_tilt", F(scenario.onboard.control.mpc.max_tilt), "rad", "", "");
  Add(s, "control.max_horizontal_speed", F(scenario.onboard.control.mpc.max_horizontal_speed),
      "m/s", "> 0", "");
  Add(s, "control.final_descent_height", F(scenario.onboard.control.landing.final_descent_height),
      "m", "> 0", "");
  Add(s, "control.final_descent_speed", F(scenario.onboard.control.landing.final_descent_speed),
      "m/s", "> 0", "");
}

void DeclareMission(Schema& s) {
  s.AddSection("mission", "take off, survey, landing signal (mission::MissionOptions)");
  const std::string m = "mission.";
  Add(s, m + "takeoff_altitude", F(scenario.onboard.mission.takeoff_altitude), "m", "> 0",
      "above launch");
  Add(s, m + "climb_speed", F(scenario.onboard.mission.climb_speed), "m/s", "> 0", "");
  Add(s, m + "transit_speed", F(scenario.onboard.mission.transit_speed), "m/s", "> 0",
      "to the survey start and back to launch");
  Add(s, m + "max_acceleration", F(scenario.onboard.mission.max_acceleration), "m/s^2", "> 0", "");
  Add(s, m + "alignment_timeout", F(scenario.onboard.mission.alignment_timeout), "s", "> 0", "");
  Add(s, m + "survey.min", F(scenario.onboard.mission.survey_min_W), "m", "< survey.max",
      "south-west corner (x, y) of the survey rectangle");
  Add(s, m + "survey.max", F(scenario.onboard.mission.survey_max_W), "m", "> survey.min",
      "north-east corner");
  Add(s, m + "survey.altitude", F(scenario.onboard.mission.survey_altitude), "m", "> 0",
      "above launch");
  Add(s, m + "survey.speed", F(scenario.onboard.mission.survey_speed), "m/s", "> 0",
      "lawn-mower speed (paper: 0.5)");
  Add(s, m + "survey.lane_spacing", F(scenario.onboard.mission.lane_spacing), "m", "> 0", "");
  using E = mission::SurveyEndAction;
  AddEnum<E>(s, m + "survey.end", F(scenario.onboard.mission.survey_end),
             {{"hold", E::kHold}, {"land_at_best", E::kLandAtBest}},
             "when the path ends before any signal: hover there, or land at the best site");
  Add(s, m + "remote_station", F(scenario.onboard.mission.remote_station_W), "m", "finite",
      "the operator's station (comms-loss landings go to the site nearest it)");
  Add(s, m + "max_site_attempts", F(scenario.onboard.mission.max_site_attempts), "", ">= 1",
      "plans tried before giving up on sites");
  Add(s, m + "failed_site_radius", F(scenario.onboard.mission.failed_site_radius), "m", ">= 0",
      "sites this close to one whose plan failed are not tried (0: only that site)");
  Add(s, m + "blocked_descent_radius", F(scenario.onboard.mission.blocked_descent_radius), "m",
      ">= 0",
      "the same for a plan that failed on a blocked descent column: the obstacle is beside that "
      "spot, and a neighbour farther from it may be clear");
  Add(s, m + "site_look_height", F(scenario.onboard.mission.site_look_height), "m", ">= 0",
      "a site whose plan failed on unseen space alone is looked at from this high above it (or "
      "the present altitude, if higher), then chosen again; once per failed_site_radius (0: "
      "never)");
  Add(s, m + "site_look_dwell", F(scenario.onboard.mission.site_look_dwell), "s", ">= 0",
      "held there for the map to take in the new views");
  Add(s, m + "max_site_slope_deg", F(scenario.onboard.mission.max_site_slope_deg), "deg", "(0, 90]",
      "a site steeper than this (its cluster's mean normal) is never chosen: the vehicle would "
      "rest tilted that much, whatever the detector's theta_th lets through");
  Add(s, m + "edge.clearance", F(scenario.onboard.mission.edge_clearance), "m", ">= 0",
      "a site is never chosen when edge.min_area of the mapped surface within this of it lies "
      "more than edge.drop below it: a roof's edge, a slab across it (0: no edge check)");
  Add(s, m + "edge.drop", F(scenario.onboard.mission.edge_drop), "m", "> 0", "");
  Add(s, m + "edge.min_area", F(scenario.onboard.mission.edge_min_area), "m^2", "> 0",
      "so a stray point makes no edge");
  Add(s, m + "structure.survey_margin", F(scenario.onboard.mission.structure_survey_margin), "m",
      ">= 0", "a designated structure's survey: its lanes this far inside the designated circle");
  Add(s, m + "structure.height_band", F(scenario.onboard.mission.structure_height_band), "m", "> 0",
      "sites on a designated structure rank by height above the street in bands this tall, "
      "then by score, then by distance from its centre");
  Add(s, m + "structure.ground_ring", F(scenario.onboard.mission.structure_ground_ring), "m", "> 0",
      "the street's height: the mapped surface on a ring this wide outside the circle");
  Add(s, m + "unhealthy_hover_time", F(scenario.onboard.mission.unhealthy_hover_time), "s", ">= 0",
      "");
  Add(s, m + "unhealthy_max_distance", F(scenario.onboard.mission.unhealthy_max_distance), "m",
      "> 0", "");
  Add(s, m + "energy.hover_power", F(scenario.onboard.mission.energy.hover_power), "W", "> 0",
      "prior of the low-battery ranking");
  Add(s, m + "energy.mass", F(scenario.onboard.mission.energy.mass), "kg", "> 0",
      "default vehicle.mass");

  s.AddSection("mission.trigger",
               "the landing signal the scenario is about. `mission.trigger: low_battery` is "
               "short for `{kind: low_battery}`",
               "kind");
  AddEnum<TriggerKind>(s, m + "trigger.kind", F(scenario.trigger),
                       {{"planned", TriggerKind::kPlanned},
                        {"low_battery", TriggerKind::kLowBattery},
                        {"comms_loss", TriggerKind::kCommsLoss},
                        {"none", TriggerKind::kNone}},
                       "planned: the operator's command at trigger.time; low_battery: charge "
                       "below trigger.threshold; comms_loss: the link goes down at trigger.time "
                       "for good; none: no signal");
  Add(s, m + "trigger.time", F(trigger_time), "s", ">= 0",
      "planned: when the operator sends it; comms_loss: when the link goes down");
  Add(s, m + "trigger.site", F(trigger_site), "", ">= 0",
      "planned: land at the detected site with this id (else near trigger.point)");
  Add(s, m + "trigger.point", F(trigger_point), "m", "finite",
      "planned: land at the detected site nearest this W point");
  Add(s, m + "trigger.threshold", F(scenario.onboard.mission.low_battery_threshold), "", "0..1",
      "state of charge below which the vehicle lands (always active)");
  Add(s, m + "trigger.timeout", F(scenario.onboard.mission.comms_loss_timeout), "s", "> 0",
      "with the link down before the comms-loss landing (always active)");
  s.AddSection(m + "trigger.target",
               "planned: the structure the operator designates. the simulator resolves it from "
               "the world's ground truth and sends the vehicle its centre and enclosing radius "
               "only; generated worlds only");
  AddEnum<TargetStructureKind>(
      s, m + "trigger.target.kind", F(target.kind),
      {{"none", TargetStructureKind::kNone},
       {"building", TargetStructureKind::kBuilding},
       {"pile", TargetStructureKind::kPile},
       {"any_structure", TargetStructureKind::kAnyStructure}},
      "building: the target.index-th building from the launch point, or the building nearest "
      "target.nearest; pile: the debris pile nearest target.nearest; any_structure: the "
      "structure of any kind nearest target.nearest; none: no structure");
  Add(s, m + "trigger.target.index", F(target.index), "", ">= 0, < buildings",
      "building: 0 is the building nearest the launch point, 1 the next, ...");
  Add(s, m + "trigger.target.nearest", F(target.nearest), "m", "finite",
      "building (instead of index), pile, any_structure: the W point (x, y) the structure "
      "nearest to is meant");
}

void DeclareScoring(Schema& s) {
  s.AddSection("success", "when a run counts as a success (all must hold)");
  Add(s, "success.max_slope_deg", F(scenario.success.max_slope_deg), "deg", "(0, 90)",
      "at rest: slope of the plane fitted to ground truth under the vehicle's footprint (rotor "
      "tips)");
  Add(s, "success.max_roughness", F(scenario.success.max_roughness_m), "m", "> 0",
      "at rest: largest distance of the ground-truth surface from that plane, under the footprint");
  Add(s, "success.max_protrusion", F(scenario.success.max_protrusion_m), "m", "> 0",
      "at rest: tallest thing above that plane under the footprint");
  Add(s, "success.max_tilt_deg", F(scenario.success.max_tilt_deg), "deg", "(0, 90)",
      "vehicle tilt after motors off and settling");
  Add(s, "success.max_impact_speed", F(scenario.success.max_impact_speed_mps), "m/s", "> 0",
      "vertical speed at any foot contact after the landing began");
  Add(s, "success.max_bounce_height", F(scenario.success.max_bounce_height_m), "m", ">= 0",
      "lift-off of the feet above ground truth after the first touchdown");
  Add(s, "success.max_touchdown_error", F(scenario.success.max_touchdown_error_m), "m", "> 0",
      "horizontal distance of touchdown from the landing target (the chosen site, or the launch "
      "point after a return to launch)");
  Add(s, "success.time_limit", F(scenario.success.time_limit_s), "s", "> 0",
      "sim time from start to motors off");
  Add(s, "success.settle_time", F(scenario.success.settle_time_s), "s", ">= 0",
      "after motors off before tilt is measured");
  Add(s, "success.on_target", F(scenario.success.on_target), "", "needs mission.trigger.target",
      "at rest inside the designated structure's ground-truth footprint and at least "
      "success.min_height_above_ground above the street round it (failure `off_structure`)");
  Add(s, "success.min_height_above_ground", F(scenario.success.min_height_above_ground_m), "m",
      "0..100", "with on_target: the feet at rest this high above the street round the structure");

  s.AddSection("outputs", "artifacts `lander run` writes besides result.json");
  Add(s, "outputs.costmaps", F(scenario.outputs.costmaps), "", "",
      "costmaps, decision map and sites overlay of the frame that chose the site");
  Add(s, "outputs.map_png", F(scenario.outputs.map_png), "", "",
      "top-down map: trajectory, sites, touchdown over the safety map");
  Add(s, "outputs.octomap", F(scenario.outputs.octomap), "", "", "the OctoMap .bt");
  Add(s, "outputs.mesh", F(scenario.outputs.mesh), "", "", "the mesh .glb");
  Add(s, "outputs.telemetry_csv", F(scenario.outputs.telemetry_csv), "", "", "telemetry.csv");
  Add(s, "outputs.telemetry_rate", F(scenario.outputs.telemetry_rate), "Hz", "> 0",
      "rows per second of telemetry.csv");

  s.AddSection("randomize",
               "what a Monte Carlo episode seed varies; applied only with `--seed N`, each from "
               "its own stream randomize.<key> of the episode seed");
  Add(s, "randomize.world_seed", F(scenario.randomize.world_seed), "", "",
      "draw world.seed (procedural worlds)");
  Add(s, "randomize.sensor_noise", F(scenario.randomize.sensor_noise), "", "",
      "the sensor noise (imus, gps, baro, compass, gusts, image and depth noise) follows the "
      "episode seed");
  Add(s, "randomize.start_position", F(scenario.randomize.start_position), "m", ">= 0",
      "start x and y each shifted uniformly in [-v, v]");
  Add(s, "randomize.start_yaw_deg", F(scenario.randomize.start_yaw_deg), "deg", "0..180",
      "start yaw shifted uniformly in [-v, v]");
  Add(s, "randomize.wind_speed", F(scenario.randomize.wind_speed), "m/s", "0 <= min <= max",
      "mean wind speed drawn uniformly");
  Add(s, "randomize.wind_direction_deg", F(scenario.randomize.wind_direction_deg), "deg",
      "min <= max", "wind direction drawn uniformly");
  Add(s, "randomize.initial_charge", F(scenario.randomize.initial_charge), "",
      "0 <= min <= max <= 1", "battery initial charge drawn uniformly");
  Add(s, "randomize.fault_time", F(scenario.randomize.fault_time), "s", ">= 0",
      "each gps / compass dropout and link loss window shifted uniformly in [-v, v] (kept >= 0)");
  Add(s, "randomize.trigger_time", F(scenario.randomize.trigger_time), "s", ">= 0",
      "the planned trigger time shifted uniformly in [-v, v] (kept >= 0)");
  Add(s, "randomize.mag_heading_error_deg", F(scenario.randomize.mag_heading_error_deg), "deg",
      "0..180",
      "the compass's constant heading error: uniform in [-v, v] added to "
      "sensors.mag.heading_error_deg");

  s.AddSection("debug",
               "TEST ONLY: makes `lander run` crash or hang on purpose, for the Monte Carlo "
               "tests. `debug: crash` is short for `{fault: crash}`",
               "fault");
  using D = DebugFault::Kind;
  AddEnum<D>(s, "debug.fault", F(scenario.debug.kind),
             {{"none", D::kNone}, {"crash", D::kCrash}, {"hang", D::kHang}},
             "crash: abort the process; hang: stop making progress forever");
  Add(s, "debug.seeds", F(scenario.debug.seeds), "", "",
      "episode seeds it strikes on (empty: every seed)");
  Add(s, "debug.at", F(scenario.debug.at_s), "s", ">= 0", "sim time it strikes");
}

#undef F

}  // namespace

void DeclareKeys(Schema& s) {
  DeclareTop(s);
  DeclareWorld(s);
  DeclareVehicle(s);
  DeclareSensors(s);
  DeclareDepth(s);
  DeclareDetector(s);
  DeclareOnboard(s);
  DeclareMission(s);
  DeclareScoring(s);
}

}  // namespace lander::scenario
