# the link to the operator goes down for good during the survey; after the timeout the vehicle
# lands at the detected site closest to the remote station
name: comms_loss
description: collapsed block, the operator link is lost during the survey
seed: 4

world:
  preset: collapsed_block
  seed: 4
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

mission:
  survey:
    min: [-5, -5]
    max: [5, 5]
    altitude: 10
    lane_spacing: 5
  remote_station: [-4, -4, 0]
  trigger:
    kind: comms_loss
    time: 55
    timeout: 5

success:
  time_limit: 240

randomize:
  world_seed: true
  start_yaw_deg: 180
  fault_time: 10
