# A fenced yard with pillars beside its patrol route, patrolled by a team of 4 (docs/
# controllers.md, "Teams"): six waypoints round the yard, 0.4 m pillars 0.8 m off the
# route on both sides. Kinematic engine, as the team study
# runs it (physics.engine=bullet runs it with physics).
version: 1
name: team_yard
description: "A fenced yard with pillars, patrolled by a team of 4 (spacing), kinematic engine"
seed: 1

workspace:
  min_m: [0, 0]
  max_m: [14, 10]
  walls: true

obstacles:
  - {type: box, name: pillar_a, position_m: [4, 2.3], size_m: [0.4, 0.4, 1.5]}
  - {type: box, name: pillar_b, position_m: [9, 0.7], size_m: [0.4, 0.4, 1.5]}
  - {type: box, name: pillar_c, position_m: [12.8, 5], size_m: [0.4, 0.4, 1.5]}
  - {type: box, name: pillar_d, position_m: [9, 8.3], size_m: [0.4, 0.4, 1.5]}
  - {type: box, name: pillar_e, position_m: [4, 9.3], size_m: [0.4, 0.4, 1.5]}
  - {type: box, name: pillar_f, position_m: [2.3, 5], size_m: [0.4, 0.4, 1.5]}
  - {type: box, name: shed, position_m: [7, 5], size_m: [3, 2, 2.5]}

physics:
  engine: kinematic  # the team study's engine; bullet runs the same team with physics
  physics_hz: 120

robot:
  urdf: robots/patrol_bot.urdf
  start:
    position_m: [1.5, 1.5]
    yaw_deg: 0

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
  waypoints_m: [[1.5, 1.5], [7, 1.5], [12.5, 1.5], [12.5, 8.5], [7, 8.5], [1.5, 8.5]]
  loop: true
  laps: 3

team:
  size: 4
  strategy: spacing

metrics:
  cross_section_point_m: [4, 1.5]
  cross_section_axis: x
