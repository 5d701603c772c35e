# a pile strewn with 10 to 20 cm debris, seen on noisy depth (ground truth plus the axial noise
# model): single frames cannot resolve the pieces, so the evidence of several views decides
# (detector.min_views). the operator designates the pile.
name: pile_fine_debris_noisy
description: hard suite - a pile with 10-20 cm debris on noisy depth (gt_noise)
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
  pile_fine_size_min: 0.1
  pile_fine_size_max: 0.2

depth:
  mode: gt_noise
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
