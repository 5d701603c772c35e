# the realistic default for statistics: the collapsed block as the paper's real vehicle would
# meet it. depth from semi-global matching of the rendered stereo pair, with the ZED's image noise
# and auto-exposure; the detector with the paper's "real" weights (c = 0.15, 0.35, 0.40, 0.10,
# threshold 0.70); every on-board process taking its compute time on the TX2 (onboard.latency
# defaults: detector 0.17 s per frame, planner 0.5 s, VO 0.03 s, mapping 0.1 s, MPC 5 ms); the
# vehicle starting from what it senses (GPS mean, barometer, compass with a per-seed heading
# error); the autopilot on its own imu; 2 m/s of wind with gusts from a drawn direction.
# `lander mc scenarios/collapsed_block_real.yaml --runs 60` is the figure to publish.
name: collapsed_block_real
description: collapsed block as the real vehicle meets it - stereo, noise, latencies, compass, wind
seed: 1

world:
  preset: collapsed_block
  seed: 1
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

camera:
  noise:  # the ZED's sensors (defaults: ~2 DN at mid-grey), one auto-exposure for the pair
    enabled: true
    auto_exposure: true

depth:
  mode: stereo
  render:  # the depth sensor's views: no shadows, reflections or sky (cheaper, and they match)
    shadows: false
    reflections: false
    skybox: false

detector:
  kind: paper
  preset: real

onboard:
  latency:  # the paper's platform (scenarios/README.md); written out so the file says it
    detector: 0.17
    vo: 0.03
    mapping: 0.1
    planner: 0.5
    mpc: 0.005

wind:
  speed: 2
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
  start_position: 1.0
  start_yaw_deg: 180
  trigger_time: 10
  wind_direction_deg: [0, 360]
  mag_heading_error_deg: 5  # the compass's constant error: declination and hard iron
