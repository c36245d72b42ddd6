# Wheel-slip study: the paper's case study 5.1 (contour, robot, sensor, TangentBug,
# case-1 FTOs) on a uniformly slippery floor, friction 0.1 (wet tiles; 0.8 is dry
# concrete). worlds/sweeps/slip.yaml sweeps the friction from 0.8 down to 0.05.
version: 1
name: slip_low_friction
description: "The paper's contour and case-1 FTOs on a uniformly slippery floor (friction 0.1)"
seed: 1

workspace:
  min_m: [0, 0]
  max_m: [12, 12]

ground:
  friction: 0.1

robot:
  urdf: robots/patrol_bot.urdf
  start:
    position_m: [1, 1]
    yaw_deg: 90

sensor:
  ray_count: 72
  fov_deg: 360
  min_range_m: 0.02
  max_range_m: 0.5
  rate_hz: 20

controller:
  avoider: tangent_bug
  rate_hz: 20
  cruise_speed_mps: 0.25

fto:
  enabled: true
  source: cat_map
  seed_xy: [0.18, 0.35]
  t_s_range_s: [2, 20]
  t_a_range_s: [0.3, 2.5]

mission:
  waypoints_m: [[1, 1], [1, 11], [11, 11], [11, 1]]
  loop: true
  laps: 1

metrics:
  cross_section_point_m: [4, 1]
  cross_section_axis: x
