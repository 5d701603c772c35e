# the same block seen through the stereo pair: depth from semi-global matching of the rendered
# images (640x480, 20 Hz), and the detector with the paper's "real" weights (c = 0.15, 0.35,
# 0.40, 0.10, threshold 0.70), as on the real vehicle
name: collapsed_block_stereo
description: collapsed block, stereo depth, real weights, planned landing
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

depth:
  mode: stereo
  render:  # the depth sensor's views: no shadows, reflections or sky (cheaper, and they match)
    shadows: false
    reflections: false
    skybox: false

detector:
  kind: paper
  preset: real

mission:
  survey:
    min: [-5, -5]
    max: [5, 5]
    altitude: 10
    lane_spacing: 5
  trigger:
    kind: planned
    time: 60
    point: [3, 3, 0]

success:
  time_limit: 240

randomize:
  world_seed: true
  start_position: 1.0
  start_yaw_deg: 180
