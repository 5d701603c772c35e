# the montecarlo tests' scenario: a short flight over a small, nearly flat world, so a batch of a
# few seeds takes seconds. take off, survey a 4 m square at 3 m, the operator's landing signal
# at 5 s, land near the launch point. a seed moves the start and the sensor noise
name: mc_tiny
description: montecarlo tests - a few seconds of flight over a small flat world
seed: 1

world:
  preset: flat_control
  seed: 3
  size_x: 12
  size_y: 12
  car_count: 0
  tree_count: 0
  pole_count: 1
  texture_size: 128

camera:
  width: 160
  height: 120
  rate: 10

depth: gt

detector:
  kind: paper
  preset: sim

mission:
  takeoff_altitude: 2
  survey:
    min: [-2, -2]
    max: [2, 2]
    altitude: 3
    speed: 1.0
    lane_spacing: 2
  trigger:
    kind: planned
    time: 5
    point: [1, 1, 0]

success:
  # every seed ends by the return to launch (its planner finds no site reachable from 3 m: the
  # hover point lies within the goal region of the unknown space above the vehicle), and with the
  # planner's 0.5 s latency per attempt seed 3 needs 55 s for it
  time_limit: 60

outputs:
  costmaps: false
  map_png: false
  octomap: false
  mesh: false
  telemetry_csv: false

randomize:
  sensor_noise: true
  start_position: 0.5
  start_yaw_deg: 90
