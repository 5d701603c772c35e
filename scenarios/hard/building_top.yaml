# land on a collapsed building's top slab: the operator designates the building nearest the
# launch point (what the vehicle is sent: its centre and the radius of its enclosing circle, no
# outline). its slabs are pancaked on crushed storeys, the lower ones tilted, the top one level,
# with broken walls round them that may stand above it, and strewn with debris that fell on it
# (40 pieces of 5 cm to 1 m per 100 m^2): level patches a footprint wide stay between the pieces,
# a 3 m patch clear of them is rare (single gt frames from the survey height: PX4's 3 m test found
# 0-58 landable patch centres on the top on six seeds, 81-400 on the clean slabs of three). the
# vehicle must come to rest on the building, at least 0.5 m above the street, not on the open
# street inside the circle.
name: building_top
description: hard suite - land on the designated collapsed building's top slab (gt depth)
seed: 1

world:
  preset: collapsed_block
  seed: 1
  size_x: 36
  size_y: 36
  ground_cell: 0.2
  building_count: 4
  # the clutter counts the suite was calibrated with (the preset's densities would scale them
  # with the area)
  car_count: 6
  tree_count: 8
  pole_count: 8
  broken_wall_count: 6
  building_size_min: 8
  building_size_max: 12
  slab_count_max: 3
  storey_height: 1.0
  slab_debris_density: 40
  flat_slab_fraction: 1.0
  wall_height_max: 3.5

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
    altitude: 11
  trigger:
    kind: planned
    time: 5
    target:
      kind: building
      index: 0

success:
  on_target: true
  min_height_above_ground: 0.5
  time_limit: 300

randomize:
  world_seed: true
  start_position: 1.0
  start_yaw_deg: 180
