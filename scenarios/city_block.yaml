# city scale: a 200 m x 200 m collapsed block at the preset's densities (67 buildings asked for,
# as many as find room; 67 cars, 89 trees, 89 poles, 67 broken walls, 4,000 pieces of debris),
# ground mesh at 0.1 m. the vehicle surveys 60 m x 60 m at 10 m, lanes 8 m apart (the 15 m x
# 11.5 m view overlaps by 3.5 m), then the operator designates the building nearest the survey's
# far corner: the vehicle must come back across the map from wherever the survey left it and land
# on that building's top. ground-truth depth and the paper's sim weights, as collapsed_block_sim.
# the survey flies at 2 m/s, not the paper's 0.5 m/s: 0.5 m/s is 18 min of flight a run (13 min
# of wall time each at real-time factor 1.4). that 2 m/s detects the sites 0.5 m/s would is not yet
# shown (issue #17).
name: city_block
description: city scale - 60 m x 60 m survey over a 200 m collapsed block, land on the building at the far corner
seed: 1

world:
  preset: collapsed_block
  seed: 1
  size_x: 200
  size_y: 200
  ground_cell: 0.1

camera:
  noise:
    enabled: false

depth:
  mode: gt
  render:
    shadows: false
    reflections: false
    skybox: false

detector:
  kind: paper
  preset: sim

mission:
  takeoff_altitude: 3
  survey:
    min: [-30, -30]
    max: [30, 30]
    altitude: 10
    speed: 2.0
    lane_spacing: 8
  trigger:
    kind: planned
    time: 330
    target:
      kind: building
      nearest: [30, 30]

success:
  on_target: true
  min_height_above_ground: 0.5
  max_slope_deg: 15
  max_tilt_deg: 10
  max_impact_speed: 1.0
  max_touchdown_error: 1.0
  time_limit: 600

randomize:
  world_seed: true
  sensor_noise: true
  start_position: 1.0
  start_yaw_deg: 180
