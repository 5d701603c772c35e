# a low-battery landing over a pile: the operator designates the pile, and while the vehicle
# surveys it the charge falls below the threshold. the low-battery rule then lands at once, at
# the cheapest site to reach on the designated structure when it knows one (else anywhere).
name: low_battery_pile
description: hard suite - the battery runs low while surveying the designated pile (gt depth)
seed: 1

world:
  preset: debris_pile
  seed: 1
  size_x: 46
  size_y: 46
  ground_cell: 0.25
  pile_count: 1
  # the clutter counts the suite was calibrated with (the preset's densities would scale them
  # with the area)
  car_count: 3
  tree_count: 3
  pole_count: 4
  broken_wall_count: 3
  pile_size_min: 12
  pile_size_max: 18

depth:
  mode: gt
  render:
    shadows: false
    reflections: false
    skybox: false

detector:
  kind: paper
  preset: sim

sensors:
  battery:
    capacity: 99.9
    initial_charge: 0.36

mission:
  survey:
    altitude: 12
  trigger:
    kind: planned
    time: 5
    threshold: 0.30
    target:
      kind: pile
      nearest: [0, 0]

success:
  on_target: true
  time_limit: 300

randomize:
  world_seed: true
  start_yaw_deg: 180
  initial_charge: [0.355, 0.365]
