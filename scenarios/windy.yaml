# a steady 4 m/s breeze towards the north-east with gusts; Monte Carlo draws the speed (2-6 m/s)
# and the direction. `lander mc windy.yaml --sweep wind.speed=0,2,4,6` sweeps the speed instead
name: windy
description: collapsed block in 4 m/s wind with gusts, planned landing
seed: 6

world:
  preset: collapsed_block
  seed: 6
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
  mode: gt
  render:  # the depth sensor's views: no shadows, reflections or sky (cheaper, and they match)
    shadows: false
    reflections: false
    skybox: false
detector: paper

wind:
  speed: 4
  direction_deg: 45
  gust_intensity: 0.2
  gust_time_constant: 1.5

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
  start_yaw_deg: 180
  wind_speed: [2, 6]
  wind_direction_deg: [0, 360]
