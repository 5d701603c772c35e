# the paper's simulation setup: a collapsed city block, ground-truth depth and noise-free views
# (as AirSim gives them), the detector with the paper's "sim" weights (c = 0.05, 0.40, 0.40,
# 0.15, threshold 0.72). the operator sends the planned landing signal a minute in: land at the
# detected site nearest a point on the block. the vehicle itself is the realistic one (its
# autopilot on its own imu, a start from its sensors, compute latencies), as in every scenario.
name: collapsed_block_sim
description: paper setup - collapsed block, ground-truth depth, sim weights, planned landing
seed: 1

world:
  preset: collapsed_block
  seed: 1
  # 30 m x 30 m around a 10 m survey, ground mesh at 0.2 m: software rendering's cost
  # grows with the ground's triangles (60 m at 0.1 m renders 4x slower, lander run's timing.stages_s)
  size_x: 30
  size_y: 30
  ground_cell: 0.2
  # the counts this scenario was tuned with (the preset's densities would scale them with the
  # area)
  building_count: 6
  car_count: 6
  tree_count: 8
  pole_count: 8
  broken_wall_count: 6

camera:
  noise:  # the paper's AirSim views are noise-free renders
    enabled: false

depth:
  mode: gt
  render:  # the depth sensor's views: no shadows, reflections or sky (cheaper, and they match)
    shadows: false
    reflections: false
    skybox: false

detector:
  kind: paper
  preset: sim

mission:
  takeoff_altitude: 3
  survey:
    min: [-5, -5]
    max: [5, 5]
    altitude: 10
    speed: 0.5
    lane_spacing: 5
  trigger:
    kind: planned
    time: 60
    point: [3, 3, 0]

success:
  max_slope_deg: 15
  max_tilt_deg: 10
  max_impact_speed: 1.0
  max_touchdown_error: 1.0
  time_limit: 240

randomize:
  world_seed: true
  sensor_noise: true
  start_position: 1.0
  start_yaw_deg: 180
  trigger_time: 10
