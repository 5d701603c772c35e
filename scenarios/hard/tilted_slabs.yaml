# tilted slabs: a heap whose slabs lie tilted between 10 and 25 deg (one in ten level).
# each tilted slab is a clean plane, smooth to any flatness or roughness test, and often the
# highest thing on the heap; only a slope test tells it from a landing site (a detector without
# one lands on it and tilts over or slides). the operator designates the pile.
# one in ten, not a quarter: with a quarter level, a stack with every slope test off still found a
# level slab in the top height band on 16 of 20 seeds, so the scenario could not tell it apart.
name: tilted_slabs
description: hard suite - a heap of slabs tilted 10 to 25 deg (gt depth)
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
  pile_slab_density: 16
  pile_slab_size_min: 2.0
  pile_slab_size_max: 4.0
  pile_level_fraction: 0.1
  pile_slab_tilt_min_deg: 10
  pile_slab_tilt_max_deg: 25
  pile_block_density: 20
  pile_fine_density: 40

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
