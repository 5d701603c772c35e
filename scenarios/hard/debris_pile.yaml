# land on a debris pile: one large heap of slabs, blocks and fine debris (the debris_pile preset)
# where level patches a footprint wide are rare (2 % to 15 % of its ground truth). the operator
# designates the pile nearest the launch point; the vehicle surveys it and must come to rest on
# the heap, at least 0.5 m above the street round it.
name: debris_pile
description: hard suite - land on the designated debris pile (gt depth)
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

mission:
  survey:
    altitude: 12
  trigger:
    kind: planned
    time: 5
    target:
      kind: pile
      nearest: [0, 0]

success:
  on_target: true
  time_limit: 300

randomize:
  world_seed: true
  start_position: 1.0
  start_yaw_deg: 180
