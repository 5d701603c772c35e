# a roof with parapets and debris: the designated building still stands, its flat roof 4 to 6 m
# up with parapets 0.6 to 1.5 m high along its edges (one side may have fallen) and debris on it.
# the sites beside the parapets are reachable only by a vertical descent from above them.
name: parapet_roof
description: hard suite - land on a standing building's roof among parapets and debris (gt depth)
seed: 1

world:
  preset: collapsed_block
  seed: 1
  size_x: 36
  size_y: 36
  ground_cell: 0.2
  building_count: 3
  # the clutter counts the suite was calibrated with (the preset's densities would scale them
  # with the area)
  car_count: 6
  tree_count: 8
  pole_count: 8
  broken_wall_count: 6
  building_size_min: 7
  building_size_max: 11
  building_standing_fraction: 1.0
  roof_height_min: 4
  roof_height_max: 6
  parapet_height_min: 0.6
  parapet_height_max: 1.5
  roof_debris_density: 25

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
  survey:
    altitude: 12
  trigger:
    kind: planned
    time: 5
    target:
      kind: building
      index: 0

success:
  on_target: true
  time_limit: 300

randomize:
  world_seed: true
  start_position: 1.0
  start_yaw_deg: 180
