# The paper's case study, section 5.1 (Curiac & Volosencu 2015): a 12 m x 12 m
# workspace without real obstacles, a square patrol contour through (1,1), (1,11),
# (11,11), (11,1), the robot at 0.25 m/s with a 0.5 m range sensor, TangentBug, and
# FTOs from Arnold's cat map seeded with x0 = 0.18, y0 = 0.35 (Table 1, case 1).
version: 1
name: paper_empty
description: "Case study 5.1: square patrol contour, no real obstacles, case-1 FTOs"
seed: 1

workspace:
  min_m: [0, 0]
  max_m: [12, 12]

ground:
  friction: 0.8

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
