# Wheel-slip study: the paper's case study 5.1 on a dry floor (friction 0.8) with ice
# (0.05) across the left and top edges and a wet corner (0.2) at (11, 1): the robot
# meets FTOs while its wheels cross from grip to ice and back.
version: 1
name: slip_icy_patches
description: "The paper's contour and case-1 FTOs, dry floor with icy patches across two edges"
seed: 1

# The paper's workspace, open, as worlds/paper_empty.yaml.
workspace:
  min_m: [0, 0]
  max_m: [12, 12]

ground:
  friction: 0.8
  patches:
    - {name: ice_left, min_m: [0.3, 3], max_m: [1.7, 7], friction: 0.05}
    - {name: ice_top, min_m: [5, 10.3], max_m: [8, 11.7], friction: 0.05}
    - {name: wet_corner, min_m: [10, 0.3], max_m: [11.7, 2], friction: 0.2}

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
