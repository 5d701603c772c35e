# open ground strewn with rubble mounds and debris piles, few buildings; noisy ground-truth depth
name: rubble_field
description: rubble field, ground-truth depth with axial noise, sim weights, planned landing
seed: 2

world:
  preset: rubble_field
  seed: 2
  # 30 m x 30 m around a 10 m survey, ground mesh at 0.2 m: software rendering's cost
  # grows with the ground's triangles (60 m at 0.1 m renders 4x slower, lander run's timing.stages_s)
  size_x: 30
  size_y: 30
  ground_cell: 0.2
  # the counts this scenario was tuned with (the preset's densities would scale them with the
  # area)
  building_count: 3
  car_count: 4
  tree_count: 5
  pole_count: 6
  broken_wall_count: 10

depth:
  mode: gt_noise
  render:  # the depth sensor's views: no shadows, reflections or sky (cheaper, and they match)
    shadows: false
    reflections: false
    skybox: false

detector: paper

mission:
  survey:
    min: [-6, -6]
    max: [6, 6]
    altitude: 10
    lane_spacing: 6
  trigger:
    kind: planned
    time: 70
    point: [-4, 4, 0]

success:
  time_limit: 240

randomize:
  world_seed: true
  start_position: 1.0
  start_yaw_deg: 180
